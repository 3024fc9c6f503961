#pragma once
// A scene split across MPI ranks (docs/mpi.md): the split made when the scene loads, and the
// field outputs gathered to rank 0, which writes results.h5 over the whole mesh.
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "crackle/communicator.hpp"
#include "crackle/scene.hpp"

namespace crackle {

// Each process that does not run across ranks (Process::runsAcrossRanks), as an error at its
// block ("loads[2]", "contact", ...) of the scene `root` read from `file`.
void refuseUnsplittable(const YAML::Node& root, const std::string& file,
                        const std::vector<std::shared_ptr<Process>>& processes, Diagnostics& diags);

// METIS's k-way split of the triangles' graph (neighbours through crack elements and shared
// nodes, weighted by work): what `crackle check --ranks` sets beside the curve's split.
std::vector<int> partitionWithMetis(const Model& whole, int ranks);

// A check each rank makes of its own part (its memory, its checkpoint): when one refuses, every
// rank does (InputError), so that none waits for the others in the run. A rank other than 0
// says why it refused on stderr (rank 0's message is the command's); rank 0, when it did not
// refuse itself, names the rank that did.
void agreeAcrossRanks(const Communicator* comm, const std::string& file, const std::function<void()>& check);

// After the mesh is discretised, before any plugin's setup: the simulation's model becomes this
// rank's part (rank 0 keeps the whole in S.whole, for the output's mesh; every rank does, with
// S.replica, when `replicate`: a process runs on the whole model).
// The triangles go to the ranks along the space-filling curve, or by METIS.
void splitAcrossRanks(Scene& S, const Communicator& comm, bool metis = false, bool replicate = false);

// Every selected field of the parts, each value from the rank that owns its node, triangle or
// crack element, into rank 0's whole model, whose field sources then give the gathered values.
class GatheredFields {
 public:
  // `selected`: output.fields (empty: all). Rank 0 fills `whole`'s field list.
  GatheredFields(const Model& part, Model* whole, const std::vector<std::string>& selected, const Communicator& comm);
  // Collective: before each write of results.h5 (and before the writer is made: the constant fields).
  void gather();

 private:
  const Model& part_;
  Model* whole_;
  const Communicator& comm_;
  std::vector<const FieldSource*> fields_;     // the part's selected fields
  std::vector<std::vector<double>> gathered_;  // rank 0: per field, the whole model's values
  std::vector<double> buffer_;
};

// Whether this rank owns entity i of its part (a node, triangle or crack element), and the whole
// model's index of each of the part's.
bool ownsEntity(const Model& part, FieldSource::On on, std::size_t i);
const std::vector<Index>& globalIndices(const Model& part, FieldSource::On on);

// Whether this build writes a split run's fields through parallel HDF5 (ParallelFields);
// otherwise they are gathered to rank 0 (GatheredFields).
bool writesFieldsInParallel();

// Every selected field that changes between outputs, each rank writing the values of what it
// owns into the datasets rank 0's ResultsWriter::beginOutput() made, through parallel HDF5
// (MPI-IO): no rank holds another's values.
class ParallelFields {
 public:
  ParallelFields(const Model& part, const std::vector<std::string>& selected, const Communicator& comm);
  // Collective: into group `group` of the HDF5 file `path`, closed by rank 0 before.
  void write(const std::string& path, const std::string& group);

 private:
  const Model& part_;
  const Communicator& comm_;
  std::vector<const FieldSource*> fields_;
  std::vector<double> values_, stored_;
  std::vector<unsigned long long> points_;  // (row, column) of each value written
  std::vector<std::size_t> owned_[3];       // per FieldSource::On: the part's entities this rank owns
};

}  // namespace crackle
