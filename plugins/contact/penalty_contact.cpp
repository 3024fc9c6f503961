#include "penalty_contact.hpp"

#include <algorithm>
#include <nlohmann/json.hpp>

#include "crackle/bulk_law.hpp"
#include "crackle/communicator.hpp"
#include "crackle/error.hpp"

namespace crackle::contact {

std::string PenaltyContact::doc() {
  return "Node-to-face penalty contact with Coulomb friction between the faces of broken crack "
         "elements, pre-existing fractures and the boundary groups listed in `surfaces`. "
         "Candidates come from a cell grid over the faces and are searched again only when a "
         "node has moved half the buffer.";
}

ParamSpec PenaltyContact::validParams() {
  ParamSpec s(doc());
  s.realOptional("normal_penalty", "Pa",
                 "contact pressure per unit penetration / element size; "
                 "default the largest Young's modulus")
      .above(0.0);
  s.realOptional("tangential_penalty", "Pa",
                 "same form, for the elastic part of friction before slip; default normal_penalty")
      .atLeast(0.0);
  s.real("friction", 0.6, "", "Coulomb friction coefficient mu_c (tan of the friction angle)").atLeast(0.0);
  s.real("buffer", 0.5, "",
         "search margin, as a fraction of the mean face length; candidates are searched again "
         "when a node has moved half of it")
      .atLeast(0.0);
  s.real("max_depth", 0.25, "", "deepest penetration treated as contact, as a fraction of the element size")
      .above(0.0)
      .atMost(1.0);
  s.stringList("surfaces", {},
               "boundary groups whose edges also take part, e.g. the outer boundaries of "
               "separate blocks");
  return s;
}

PenaltyContact::PenaltyContact(const Params& p) {
  normal_given_ = p.has("normal_penalty");
  tangential_given_ = p.has("tangential_penalty");
  if (normal_given_) settings_.normal_penalty = p.real("normal_penalty");
  if (tangential_given_) settings_.tangential_penalty = p.real("tangential_penalty");
  settings_.friction = p.real("friction");
  settings_.buffer = p.real("buffer");
  settings_.max_depth = p.real("max_depth");
  surfaces_ = p.stringList("surfaces");
  surfaces_place_ = p.place("surfaces");
  block_place_ = p.where();
}

bool PenaltyContact::setup(Model& m, RunContext& ctx) {
  std::vector<Index> groups;
  for (const std::string& name : surfaces_) {
    const auto it = std::find(m.boundary_names.begin(), m.boundary_names.end(), name);
    if (it == m.boundary_names.end()) {
      std::string known;
      for (const auto& b : m.boundary_names) known += (known.empty() ? "" : ", ") + b;
      throw InputError(surfaces_place_, "contact surface '" + name + "' is not a boundary group of the mesh (groups: " +
                                            (known.empty() ? "none" : known) + ")");
    }
    groups.push_back(static_cast<Index>(it - m.boundary_names.begin()));
  }
  if (!normal_given_) {
    double e_max = 0.0;
    for (const auto& g : m.materials)
      if (g.law) e_max = std::max(e_max, g.law->youngsModulus());
    if (e_max <= 0.0)
      throw InputError(block_place_, "contact: normal_penalty is not given and no material has a Young's modulus");
    // 1 x E, not the 10 x E of the crack elements: see docs/contact.md ("Choosing the penalty").
    settings_.normal_penalty = e_max;
  }
  if (!tangential_given_) settings_.tangential_penalty = settings_.normal_penalty;
  engine_ = Engine(settings_);
  // Split: the whole model's surface, pairs and forces on every rank alike (the part's nodes get
  // their forces in the serial order); the whole model's node numbers in messages.
  replica_ = ctx.replica;
  Model& scope = replica_ ? replica_->prepare() : m;
  engine_.setup(scope, groups);
  engine_.countWorkOn(replica_);
  return engine_.canTouch(scope);
}

void PenaltyContact::addForces(Model& m) {
  if (!replica_) return engine_.addForces(m);
  if (engine_.surface().faces().size() == 0) return;                  // the same on every rank
  const std::vector<Index>& nodes = engine_.surface().slaves().node;  // every node a pair reads
  replica_->pullDisplacements(nodes);
  replica_->lendForces(nodes);
  engine_.addForces(replica_->model());
  replica_->returnForces(nodes);
}

double PenaltyContact::stableTimeStep(const Model& m, std::string& who) const {
  Index node = kNone;
  const double dt = engine_.stableTimeStep(replica_ ? replica_->model() : m, node);
  if (node != kNone) who = "contact penalty at node " + std::to_string(node);
  return dt;
}

double PenaltyContact::worstStableTimeStep(const Model& m, std::string& who) const {
  Index node = kNone;
  const double dt = engine_.worstStableTimeStep(replica_ ? replica_->model() : m, node);
  if (node != kNone) who = "contact penalty at node " + std::to_string(node) + ", every crack element broken";
  return dt;
}

void PenaltyContact::afterStep(Model& m, RunContext& ctx) {
  if (replica_) {
    Model& whole = replica_->model();
    engine_.accumulateWork(whole);
    const std::vector<Index>& broke = replica_->brokenThisStep(ctx.broke_this_step);
    if (!broke.empty()) engine_.addBroken(whole, broke);
    return;
  }
  engine_.accumulateWork(m);
  if (ctx.broke_this_step && !ctx.broke_this_step->empty()) engine_.addBroken(m, *ctx.broke_this_step);
}

// Active pairs whose slave is one rank's and a node of whose face is another's: contact across a
// border of the split.
long PenaltyContact::activePairsAcrossRanks() const {
  const Pairs& P = engine_.pairs();
  const Faces& f = engine_.surface().faces();
  const std::vector<Index>& slave_node = engine_.surface().slaves().node;
  const std::vector<int>& rank = replica_->nodeRanks();
  long across = 0;
  for (Index k = 0; k < P.size(); ++k) {
    const int r = rank[static_cast<std::size_t>(slave_node[static_cast<std::size_t>(P.slave[k])])];
    if (!P.active[k] || r != replica_->comm().rank()) continue;  // each pair counted by its slave's owner
    const Index e = P.face[k];
    across += rank[static_cast<std::size_t>(f.n0[e])] != r || rank[static_cast<std::size_t>(f.n1[e])] != r;
  }
  return across;
}

void PenaltyContact::finish(Model&, RunContext& ctx, nlohmann::json& summary) {
  long active = engine_.activeCount();  // split: each rank's pairs, summed
  if (ctx.comm) ctx.comm->sum(&active, 1);
  summary["contact"] = {{"faces", engine_.surface().faces().size()},
                        {"candidate_pairs", engine_.pairs().size()},
                        {"active_pairs", active},
                        {"searches", engine_.searches()},
                        {"normal_penalty_Pa", settings_.normal_penalty},
                        {"work_J_per_m", sumOver(ctx.comm, engine_.work())}};
  if (replica_) {
    long across = activePairsAcrossRanks();
    ctx.comm->sum(&across, 1);
    summary["contact"]["active_pairs_across_ranks"] = across;
  }
}

}  // namespace crackle::contact
