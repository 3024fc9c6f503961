#include "crackle/mpi_ranks.hpp"

#include <cstdlib>
#include <stdexcept>

#ifdef CRACKLE_WITH_MPI
#include <mpi.h>
#endif

namespace crackle {

bool launchedByMpi() {
  // Open MPI's mpirun, PMIx (srun, Open MPI 4+) and MPICH's Hydra set these in each rank.
  for (const char* v : {"OMPI_COMM_WORLD_SIZE", "PMIX_RANK", "PMI_SIZE"})
    if (std::getenv(v)) return true;
  return false;
}

#ifdef CRACKLE_WITH_MPI

bool builtWithMpi() { return true; }

namespace {

class MpiCommunicator final : public Communicator {
 public:
  MpiCommunicator() {
    MPI_Comm_rank(MPI_COMM_WORLD, &rank_);
    MPI_Comm_size(MPI_COMM_WORLD, &size_);
  }
  int rank() const override { return rank_; }
  int size() const override { return size_; }
  void sum(double* v, int n) const override { MPI_Allreduce(MPI_IN_PLACE, v, n, MPI_DOUBLE, MPI_SUM, MPI_COMM_WORLD); }
  void sum(long* v, int n) const override { MPI_Allreduce(MPI_IN_PLACE, v, n, MPI_LONG, MPI_SUM, MPI_COMM_WORLD); }
  void min(double* v, int n) const override { MPI_Allreduce(MPI_IN_PLACE, v, n, MPI_DOUBLE, MPI_MIN, MPI_COMM_WORLD); }
  bool any(bool mine) const override {
    int v = mine ? 1 : 0;
    MPI_Allreduce(MPI_IN_PLACE, &v, 1, MPI_INT, MPI_LOR, MPI_COMM_WORLD);
    return v != 0;
  }
  int rankOfMin(double value) const override {
    struct {
      double value;
      int rank;
    } in{value, rank_}, out{};
    MPI_Allreduce(&in, &out, 1, MPI_DOUBLE_INT, MPI_MINLOC, MPI_COMM_WORLD);  // the lowest rank on a tie
    return out.rank;
  }
  void broadcast(std::string& text, int root) const override {
    long n = static_cast<long>(text.size());
    MPI_Bcast(&n, 1, MPI_LONG, root, MPI_COMM_WORLD);
    text.resize(static_cast<std::size_t>(n));
    MPI_Bcast(text.data(), static_cast<int>(n), MPI_CHAR, root, MPI_COMM_WORLD);
  }
  std::vector<std::string> gather(const std::string& mine, int root) const override {
    int n = static_cast<int>(mine.size());
    std::vector<int> counts(rank_ == root ? static_cast<std::size_t>(size_) : 0), offsets;
    MPI_Gather(&n, 1, MPI_INT, counts.data(), 1, MPI_INT, root, MPI_COMM_WORLD);
    std::string all;
    if (rank_ == root) {
      long total = 0;
      for (int c : counts) {
        offsets.push_back(static_cast<int>(total));
        total += c;
      }
      if (total > 2147483647L) throw std::runtime_error("MPI gather of more than 2 GiB");
      all.resize(static_cast<std::size_t>(total));
    }
    MPI_Gatherv(mine.data(), n, MPI_CHAR, all.data(), counts.data(), offsets.data(), MPI_CHAR, root, MPI_COMM_WORLD);
    std::vector<std::string> out;
    for (std::size_t r = 0; r < counts.size(); ++r)
      out.push_back(all.substr(static_cast<std::size_t>(offsets[r]), static_cast<std::size_t>(counts[r])));
    return out;
  }
  void exchange(const std::vector<int>& peers, const std::vector<std::vector<double>>& send,
                std::vector<std::vector<double>>& receive) const override {
    requests_.resize(2 * peers.size());  // its capacity kept: no allocation after the first step
    for (std::size_t k = 0; k < peers.size(); ++k) {
      MPI_Irecv(receive[k].data(), static_cast<int>(receive[k].size()), MPI_DOUBLE, peers[k], kHaloTag, MPI_COMM_WORLD,
                &requests_[2 * k]);
      MPI_Isend(send[k].data(), static_cast<int>(send[k].size()), MPI_DOUBLE, peers[k], kHaloTag, MPI_COMM_WORLD,
                &requests_[2 * k + 1]);
    }
    MPI_Waitall(static_cast<int>(requests_.size()), requests_.data(), MPI_STATUSES_IGNORE);
  }
  void allGather(const std::vector<double>& mine, std::vector<double>& all, std::vector<int>& counts) const override {
    const int n = static_cast<int>(mine.size());
    counts.resize(static_cast<std::size_t>(size_));
    MPI_Allgather(&n, 1, MPI_INT, counts.data(), 1, MPI_INT, MPI_COMM_WORLD);
    offsets_.resize(static_cast<std::size_t>(size_));
    long total = 0;
    for (int r = 0; r < size_; ++r) {
      offsets_[static_cast<std::size_t>(r)] = static_cast<int>(total);
      total += counts[static_cast<std::size_t>(r)];
    }
    if (total > 2147483647L) throw std::runtime_error("MPI all-gather of more than 2^31 values");
    all.resize(static_cast<std::size_t>(total));
    MPI_Allgatherv(mine.data(), n, MPI_DOUBLE, all.data(), counts.data(), offsets_.data(), MPI_DOUBLE, MPI_COMM_WORLD);
  }
  [[noreturn]] void abort(int code) const override {
    MPI_Abort(MPI_COMM_WORLD, code);
    std::_Exit(code);
  }

 private:
  static constexpr int kHaloTag = 17;
  int rank_ = 0, size_ = 1;
  mutable std::vector<MPI_Request> requests_;
  mutable std::vector<int> offsets_;
};

}  // namespace

MpiRanks::MpiRanks() {
  if (!launchedByMpi()) return;
  int provided = 0;
  MPI_Init_thread(nullptr, nullptr, MPI_THREAD_FUNNELED, &provided);
  initialised_ = true;
  if (provided < MPI_THREAD_FUNNELED) throw std::runtime_error("the MPI library cannot be used beside OpenMP threads");
  auto comm = std::make_unique<MpiCommunicator>();
  if (comm->size() > 1) comm_ = std::move(comm);
}

MpiRanks::~MpiRanks() {
  comm_.reset();
  if (initialised_) MPI_Finalize();
}

#else

bool builtWithMpi() { return false; }
MpiRanks::MpiRanks() {}
MpiRanks::~MpiRanks() = default;

#endif

}  // namespace crackle
