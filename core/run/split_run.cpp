#include "crackle/split_run.hpp"

#include <algorithm>
#include <cstring>
#include <iostream>
#include <optional>

#include "crackle/output.hpp"
#include "crackle/whole_replica.hpp"

namespace crackle {

void refuseUnsplittable(const YAML::Node& R, const std::string& file,
                        const std::vector<std::shared_ptr<Process>>& processes, Diagnostics& diags) {
  for (const auto& p : processes) {
    if (!p) continue;
    if (p->runsAcrossRanks()) {
      Place where;
      std::string why;
      if (p->refusesAcrossRanks(where, why))
        diags.error(where, "'" + p->name() + "' (" + p->typeName() + "): " + why + " (docs/mpi.md)");
      continue;
    }
    // Its block: a list entry "loads[2]" or a block of its own ("contact", "fluid", "events").
    const std::string& name = p->name();
    YAML::Node node;
    if (const auto open = name.find('['); open != std::string::npos) {
      node = R[name.substr(0, open)][std::stoul(name.substr(open + 1))];
    } else if (R[name]) {
      node = R[name];
    }
    diags.error(node ? placeOf(node, file) : Place{file},
                "'" + name + "' (" + p->typeName() +
                    ") does not run across MPI ranks yet (docs/mpi.md): run this scene on one process, without "
                    "mpirun");
  }
}

void agreeAcrossRanks(const Communicator* comm, const std::string& file, const std::function<void()>& check) {
  if (!comm) return check();
  std::optional<InputError> mine;
  try {
    check();
  } catch (const InputError& e) {
    mine = e;
    if (comm->rank() != 0)
      for (const Diagnostic& d : e.diagnostics())
        std::cerr << "crackle: rank " << comm->rank() << ": " << d.str() << "\n";
  }
  const int refused = comm->rankOfMin(mine ? 0.0 : 1.0);
  if (!comm->any(mine.has_value())) return;
  if (mine) throw *mine;
  throw InputError(Place{file}, "rank " + std::to_string(refused) + " refused the run (its message above)");
}

void splitAcrossRanks(Scene& S, const Communicator& comm, bool metis, bool replicate) {
  Model& model = S.sim->model();
  const std::vector<int> triangle_rank =
      metis ? partitionWithMetis(model, comm.size()) : partitionAlongCurve(model, comm.size());
  if (comm.rank() == 0) S.partition = partitionStats(model, triangle_rank, comm.size());  // rank 0's summary
  Model whole = std::move(model);
  model = Model{};
  extractPart(whole, triangle_rank, comm.size(), comm.rank(), model);
  if (comm.rank() == 0 || replicate) S.whole = std::make_unique<Model>(std::move(whole));
  if (replicate) {
    S.replica = std::make_unique<WholeReplica>(*S.whole, model, comm, nodeOwners(*S.whole, triangle_rank));
    S.sim->setReplica(S.replica.get());
  }
  S.sim->setCommunicator(&comm);
  S.comm = &comm;
  // Which rank counts each triangle: the split, to look at in ParaView.
  const Model* part = &model;
  FieldSource rank{FieldSource::On::Triangle, "rank", 1, [part](std::vector<double>& out) {
                     std::fill(out.begin(), out.end(), static_cast<double>(part->partition.rank));
                   }};
  rank.constant = rank.integer = true;
  model.fields.push_back(std::move(rank));
}

bool ownsEntity(const Model& m, FieldSource::On on, std::size_t i) {
  const Partition& p = m.partition;
  switch (on) {
    case FieldSource::On::Node: return static_cast<Index>(i) < p.owned_nodes;
    case FieldSource::On::Triangle: return p.triangle_owned[i] != 0;
    case FieldSource::On::Crack: return p.crack_owned[i] != 0;
  }
  return false;
}

const std::vector<Index>& globalIndices(const Model& m, FieldSource::On on) {
  const Partition& p = m.partition;
  return on == FieldSource::On::Node       ? p.node_global
         : on == FieldSource::On::Triangle ? p.triangle_global
                                           : p.crack_global;
}

namespace {

template <class T>
void put(std::string& out, T v) {
  out.append(reinterpret_cast<const char*>(&v), sizeof v);
}
template <class T>
T take(const char*& in) {
  T v;
  std::memcpy(&v, in, sizeof v);
  in += sizeof v;
  return v;
}

}  // namespace

GatheredFields::GatheredFields(const Model& part, Model* whole, const std::vector<std::string>& selected,
                               const Communicator& comm)
    : part_(part), whole_(whole), comm_(comm) {
  for (const FieldSource& f : part.fields)
    if (selected.empty() || std::find(selected.begin(), selected.end(), f.name) != selected.end())
      fields_.push_back(&f);
  if (comm.rank() != 0) return;
  gathered_.resize(fields_.size());
  whole->fields.clear();
  for (std::size_t k = 0; k < fields_.size(); ++k) {
    FieldSource f = *fields_[k];
    gathered_[k].assign(entityCount(*whole, f.on) * static_cast<std::size_t>(f.components), 0.0);
    f.fill = [this, k](std::vector<double>& out) { std::copy(gathered_[k].begin(), gathered_[k].end(), out.begin()); };
    whole->fields.push_back(std::move(f));
  }
}

void GatheredFields::gather() {
  // One message per rank and output: per field, (whole-model index, values) of what it owns.
  std::string mine;
  for (const FieldSource* f : fields_) {
    const std::size_t n = entityCount(part_, f->on), c = static_cast<std::size_t>(f->components);
    buffer_.assign(n * c, 0.0);
    f->fill(buffer_);
    const std::vector<Index>& global = globalIndices(part_, f->on);
    for (std::size_t i = 0; i < n; ++i) {
      if (!ownsEntity(part_, f->on, i)) continue;
      put(mine, global[i]);
      mine.append(reinterpret_cast<const char*>(buffer_.data() + i * c), c * sizeof(double));
    }
    put(mine, kNone);  // the field's end
  }
  const std::vector<std::string> all = comm_.gather(mine, 0);
  if (comm_.rank() != 0) return;
  for (const std::string& from : all) {
    const char* in = from.data();
    for (std::size_t k = 0; k < fields_.size(); ++k) {
      const std::size_t c = static_cast<std::size_t>(fields_[k]->components);
      for (Index g = take<Index>(in); g != kNone; g = take<Index>(in)) {
        std::memcpy(gathered_[k].data() + static_cast<std::size_t>(g) * c, in, c * sizeof(double));
        in += c * sizeof(double);
      }
    }
  }
}

}  // namespace crackle
