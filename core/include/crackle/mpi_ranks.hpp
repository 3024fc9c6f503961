#pragma once
// The MPI ranks of a `crackle run` started by an MPI launcher (mpirun, srun), in the
// -DCRACKLE_MPI=ON build (docs/mpi.md). For the executable, not for plugins, which see only
// the Communicator.
#include <memory>

#include "crackle/communicator.hpp"

namespace crackle {

// Whether this build can split a run across MPI ranks.
bool builtWithMpi();
// Whether this process was started by an MPI launcher (its environment says so).
bool launchedByMpi();

// MPI initialised for the process's life (funnelled: only the thread that steps calls MPI), or
// nothing when not launched by MPI or built without it. comm() is null unless there are at
// least two ranks: one rank runs the serial code.
class MpiRanks {
 public:
  MpiRanks();
  ~MpiRanks();
  MpiRanks(const MpiRanks&) = delete;
  MpiRanks& operator=(const MpiRanks&) = delete;
  const Communicator* comm() const { return comm_.get(); }

 private:
  bool initialised_ = false;
  std::unique_ptr<Communicator> comm_;
};

}  // namespace crackle
