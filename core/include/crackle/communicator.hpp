#pragma once
// The ranks of a run split across processes (MPI in the -DCRACKLE_MPI=ON build, docs/mpi.md),
// as the kernel and plugins see them: no MPI header here, so a plugin needs none. Every call is
// collective (each rank makes it, in the same order) except rank() and size().
#include <string>
#include <vector>

namespace crackle {

class Communicator {
 public:
  virtual ~Communicator();
  virtual int rank() const = 0;
  virtual int size() const = 0;
  // In place, over every rank: each gets the result.
  virtual void sum(double* values, int n) const = 0;
  virtual void sum(long* values, int n) const = 0;
  virtual void min(double* values, int n) const = 0;
  virtual bool any(bool mine) const = 0;
  // The lowest rank that holds the smallest `value`.
  virtual int rankOfMin(double value) const = 0;
  virtual void broadcast(std::string& text, int root) const = 0;
  // At `root`, every rank's `mine` in rank order (elsewhere: empty).
  virtual std::vector<std::string> gather(const std::string& mine, int root) const = 0;
  // Sends send[k] to peers[k] and receives receive[k] (already of the agreed size) from it.
  virtual void exchange(const std::vector<int>& peers, const std::vector<std::vector<double>>& send,
                        std::vector<std::vector<double>>& receive) const = 0;
  // Every rank's `mine` (its own count of values), in rank order, into `all` on every rank;
  // counts[r] gets rank r's count. Both keep their capacity: no allocation once they are large
  // enough.
  virtual void allGather(const std::vector<double>& mine, std::vector<double>& all, std::vector<int>& counts) const = 0;
  // Ends every rank's process with `code`: the way out when one rank fails alone.
  [[noreturn]] virtual void abort(int code) const = 0;
};

// sum() of one value.
inline double sumOver(const Communicator* comm, double v) {
  if (comm) comm->sum(&v, 1);
  return v;
}

}  // namespace crackle
