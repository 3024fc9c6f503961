// A split run's fields through parallel HDF5 (docs/mpi.md): each rank writes what it owns into
// the datasets rank 0 made. Parallel HDF5's file access takes an MPI communicator, so this file
// includes mpi.h beside core/run/mpi_ranks.cpp; built so only with -DCRACKLE_MPI=ON and Debian's
// libhdf5-openmpi-dev (CRACKLE_PARALLEL_HDF5).
#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "crackle/output.hpp"
#include "crackle/split_run.hpp"

#ifdef CRACKLE_PARALLEL_HDF5
#include <hdf5.h>
#include <mpi.h>
#endif

namespace crackle {

#ifdef CRACKLE_PARALLEL_HDF5

bool writesFieldsInParallel() { return true; }

namespace {

static_assert(sizeof(hsize_t) == sizeof(unsigned long long));

// An HDF5 handle, closed however the scope ends.
struct Handle {
  hid_t id;
  herr_t (*close)(hid_t);
  ~Handle() {
    if (id >= 0) close(id);
  }
};

std::size_t globalCount(const Model& part, FieldSource::On on) {
  const Partition& p = part.partition;
  return static_cast<std::size_t>(on == FieldSource::On::Node       ? p.global_nodes
                                  : on == FieldSource::On::Triangle ? p.global_triangles
                                                                    : p.global_cracks);
}

}  // namespace

ParallelFields::ParallelFields(const Model& part, const std::vector<std::string>& selected, const Communicator& comm)
    : part_(part), comm_(comm) {
  // The fields rank 0's writer writes at each output, in its order (every rank the same list:
  // opening and closing a dataset is collective).
  std::vector<std::string> names = selected;
  if (names.empty())
    for (const FieldSource& f : part.fields) names.push_back(f.name);
  for (const std::string& name : names) {
    const auto it =
        std::find_if(part.fields.begin(), part.fields.end(), [&](const FieldSource& f) { return f.name == name; });
    if (it == part.fields.end() || it->constant || globalCount(part, it->on) == 0) continue;
    if (std::find(fields_.begin(), fields_.end(), &*it) == fields_.end()) fields_.push_back(&*it);
  }
  for (const FieldSource::On on : {FieldSource::On::Node, FieldSource::On::Triangle, FieldSource::On::Crack})
    for (std::size_t i = 0; i < entityCount(part, on); ++i)
      if (ownsEntity(part, on, i)) owned_[static_cast<int>(on)].push_back(i);
}

void ParallelFields::write(const std::string& path, const std::string& group) {
  const auto fail = [&](const std::string& what) {
    throw std::runtime_error(path + ": cannot write " + what + " through parallel HDF5 (rank " +
                             std::to_string(comm_.rank()) + ")");
  };
  Handle fapl{H5Pcreate(H5P_FILE_ACCESS), H5Pclose};
  if (fapl.id < 0 || H5Pset_fapl_mpio(fapl.id, MPI_COMM_WORLD, MPI_INFO_NULL) < 0) fail("(its file access)");
  Handle file{H5Fopen(path.c_str(), H5F_ACC_RDWR, fapl.id), H5Fclose};
  if (file.id < 0) fail("(cannot open it)");
  std::vector<int> integers;
  for (const FieldSource* f : fields_) {
    const std::size_t n = entityCount(part_, f->on), comps = static_cast<std::size_t>(f->components);
    values_.assign(n * comps, 0.0);
    f->fill(values_);
    const std::vector<Index>& global = globalIndices(part_, f->on);
    for (const StoredArray& a : storedArrays(*f)) {
      const std::string name = group + "/" + a.name;
      Handle set{H5Dopen2(file.id, name.c_str(), H5P_DEFAULT), H5Dclose};
      if (set.id < 0) fail(name);
      const std::size_t width = static_cast<std::size_t>(a.components);
      stored_.clear();
      points_.clear();
      for (const std::size_t i : owned_[static_cast<int>(f->on)])
        for (std::size_t k = 0; k < width; ++k) {
          const std::size_t from = a.component >= 0 ? static_cast<std::size_t>(a.component) : k;
          stored_.push_back(a.component >= 0 || k < comps ? values_[comps * i + from] : 0.0);  // z of a 2-D vector: 0
          points_.push_back(static_cast<unsigned long long>(global[i]));
          if (width > 1) points_.push_back(k);
        }
      if (stored_.empty()) continue;  // independent writes: a rank that owns none writes none
      Handle space{H5Dget_space(set.id), H5Sclose};
      const hsize_t count = stored_.size();
      Handle memory{H5Screate_simple(1, &count, nullptr), H5Sclose};
      if (H5Sselect_elements(space.id, H5S_SELECT_SET, count, reinterpret_cast<const hsize_t*>(points_.data())) < 0)
        fail(name + " (its selection)");
      herr_t status;
      if (f->integer) {
        integers.resize(stored_.size());
        for (std::size_t i = 0; i < stored_.size(); ++i) integers[i] = static_cast<int>(std::lround(stored_[i]));
        status = H5Dwrite(set.id, H5T_NATIVE_INT32, memory.id, space.id, H5P_DEFAULT, integers.data());
      } else {
        status = H5Dwrite(set.id, H5T_NATIVE_DOUBLE, memory.id, space.id, H5P_DEFAULT, stored_.data());
      }
      if (status < 0) fail(name);
    }
  }
}

#else

bool writesFieldsInParallel() { return false; }

ParallelFields::ParallelFields(const Model& part, const std::vector<std::string>&, const Communicator& comm)
    : part_(part), comm_(comm) {
  throw std::logic_error("this build has no parallel HDF5 (writesFieldsInParallel())");
}

void ParallelFields::write(const std::string&, const std::string&) {}

#endif

}  // namespace crackle
