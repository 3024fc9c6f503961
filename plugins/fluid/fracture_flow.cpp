#include "fracture_flow.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <limits>
#include <nlohmann/json.hpp>
#include <numbers>

#include "crackle/bulk_law.hpp"
#include "crackle/crack_geometry.hpp"
#include "fluid_input.hpp"

namespace crackle::fluid {

std::string FractureFlow::doc() {
  return "Viscous fluid in the wet crack network: one pressure per wet crack element and one in the well (the "
         "source), flow between elements that share a mesh vertex by the cubic law q = -(a^3 / 12 mu) dp/ds with "
         "a = max(opening, min_aperture), mass kept per element with the fluid's compressibility, optional Carter "
         "leak-off; explicit, sub-cycled inside each mechanical step at its own stable limit. Each element's "
         "pressure pushes its faces. Writes fluid_pressure.csv (the well), fluid_profile.csv (every wet element at "
         "each output) and /series/fluid.";
}

ParamSpec FractureFlow::validParams() {
  ParamSpec s(doc());
  s.stringRequired("source",
                   "edge group wetted from the start: a hole (with its perforations), or an interface group; or a "
                   "well of geometry.wells, whose clusters share its flow through their perforations");
  s.realOptional("rate", "m^2/s",
                 "injected volume per metre of thickness per second (rate control); times `history`; at least 0 "
                 "(a driver injects: it has no fluid to withdraw)")
      .atLeast(0.0);
  s.realOptional("pressure", "Pa", "well pressure (pressure control); times `history`").atLeast(0.0);
  s.block("history", loads::TimeHistory::spec(), "factor on `rate` or `pressure` against time (stages, shut-in)", true);
  s.real("viscosity", 1e-3, "Pa s",
         "dynamic viscosity mu of the fluid (water: 1 mPa s, air 18 uPa s); from 1e-8 Pa s (the flow's sub-steps "
         "per step grow as 1 / mu: below that they pass any bound) to 1e6 Pa s (heavier than bitumen)")
      .atLeast(1e-8)
      .atMost(1e6);
  s.real("fluid_bulk_modulus", 2.2e9, "Pa",
         "bulk modulus K_f of the fluid (water: 2.2 GPa); at most 1e14 Pa (500 times steel's: the step falls as "
         "1 / sqrt(K_f))")
      .above(0.0)
      .atMost(1e14);
  s.real("min_aperture", 1e-6, "m",
         "least hydraulic aperture: a closed or barely open element conducts and stores as if this open; from 1 nm "
         "to 1 mm (the conductance grows as its cube: a wider one makes every closed element a channel and the "
         "sub-steps per step pass any bound)")
      .atLeast(1e-9)
      .atMost(1e-3);
  s.integer("max_substeps", 100000,
            "most flow sub-steps in one mechanical step (each at the flow's stable limit); beyond it the run stops "
            "(exit 3) naming the cell that needs them, rather than run on for days (the committed scenes need "
            "at most a few hundred)")
      .atLeast(1)
      .atMost(1000000000);
  s.choice(
      "wet", "broken", {"broken", "opened"},
      "which crack elements join the network: broken ones, or also those opened past their peak (damaged in Mode I)");
  s.real("system_volume", 0.0, "m^2",
         "fluid volume outside the mesh per metre of thickness (wellbore, pipes): adds to the well")
      .atLeast(0.0);
  ParamSpec leak(
      "Carter leak-off from both faces of each wet element: velocity C_L / sqrt(t - t_0), t_0 when fluid reached it");
  leak.realRequired("coefficient", "",
                    "Carter's coefficient C_L in m s^-1/2 (written as a plain number: units take integer powers)")
      .atLeast(0.0);
  s.block("leak_off", leak, "fluid lost into the rock through the fracture faces (optional)");
  s.realOptional("G_I", "J/m^2",
                 "Mode I fracture energy of the rock the fracture opens, for the dimensionless toughness K_m that "
                 "`crackle check` prints (rate control)")
      .above(0.0);
  s.string("material", "", "material whose E' enters K_m (default: the scene's first)");
  s.realOptional("height", "m",
                 "fracture height H that turns the per-metre rates of a well `source` into the well's, for its "
                 "perforation friction (required with a well)")
      .above(0.0);
  ParamSpec perforation(
      "Perforation friction of a well's clusters: p_well - p_i = 8 rho (Q_i H)^2 / (pi^2 C_d^2 n^2 d^4)");
  perforation.real("discharge_coefficient", 0.8, "", "C_d of the perforations (about 0.6 sharp, 0.9 eroded)")
      .above(0.0)
      .atMost(1.0);
  perforation.real("fluid_density", 1000.0, "kg/m^3", "density rho of the fluid").above(0.0);
  s.block("perforation", perforation, "the perforations of a well `source`", true);
  s.realOptional("every", "s",
                 "time between rows of fluid_pressure.csv (default: the output interval, at most end / 200)")
      .above(0.0);
  return s;
}

FractureFlow::FractureFlow(const Params& p)
    : params_(p),
      rate_control_(p.has("rate")),
      value_(0.0),
      bulk_modulus_(p.real("fluid_bulk_modulus")),
      viscosity_(p.real("viscosity")),
      min_aperture_(p.real("min_aperture")),
      system_volume_(p.real("system_volume")),
      max_substeps_allowed_(p.integer("max_substeps")),
      history_(p.block("history")) {
  if (p.has("rate") == p.has("pressure"))
    throw InputError(p.has("rate") ? p.place("pressure") : p.where(),
                     "fluid: give exactly one of 'rate' (rate control) or 'pressure' (pressure control)");
  value_ = rate_control_ ? p.real("rate") : p.real("pressure");
  requireNonNegativeHistory(p);
  if (p.has("leak_off")) leak_coefficient_ = p.block("leak_off").real("coefficient");
  record_.setEvery(p.has("every") ? p.real("every") : 0.0);
}

FractureFlow::~FractureFlow() {
  if (profile_) std::fclose(profile_);
}

// The part of each crack element's volume the fluid may hold: the area between its faces plus
// what its initial aperture holds (WetCavity's measure).
static double elementVolume(const Model& m, Index c) {
  return crackArea(m, c) + m.cracks.aperture0[c] * m.cracks.length0[c];
}

// p (L/2) (-dy, dx) on both ends of face i -> j (the solid on its left).
static void pushFace(Nodes& N, Index i, Index j, double p) {
  const double fx = -0.5 * p * (N.y(j) - N.y(i)), fy = 0.5 * p * (N.x(j) - N.x(i));
  N.fx[i] += fx;
  N.fy[i] += fy;
  N.fx[j] += fx;
  N.fy[j] += fy;
}

static void pushElement(Model& m, Index c, double p) {
  const auto [a1, a2, b1, b2] = m.cracks.nodes[c];
  pushFace(m.nodes, a1, a2, p);
  pushFace(m.nodes, b2, b1, p);
}

// Each inlet's spring (physics as in `injection`): sum |dV/dx_i|^2 / m_i over its faces, and the
// sources' centre.
void FractureFlow::measureInletSprings(Model& m) {
  Nodes& N = m.nodes;
  std::vector<double> fx = N.fx, fy = N.fy;  // setup only: keep the accumulators as they were
  double sx = 0.0, sy = 0.0, count = 0.0;
  inlet_omega2_.assign(inlets_, 0.0);
  for (std::size_t i = 0; i < inlets_; ++i) {
    std::fill(N.fx.begin(), N.fx.end(), 0.0);
    std::fill(N.fy.begin(), N.fy.end(), 0.0);
    if (!well_mode_) cavity_.addSourceForces(m, 1.0);
    for (Index k = inletBegin(i); k < inletEnd(i); ++k)
      pushElement(m, cavity_.wetList()[static_cast<std::size_t>(k)], 1.0);
    for (std::size_t n = 0; n < N.fx.size(); ++n) {
      const double g2 = N.fx[n] * N.fx[n] + N.fy[n] * N.fy[n];
      if (g2 > 0.0) {
        inlet_omega2_[i] += g2 / N.mass[n];
        sx += N.X[n];
        sy += N.Y[n];
        count += 1.0;
      }
    }
  }
  N.fx = fx;
  N.fy = fy;
  source_x_ = count > 0 ? sx / count : 0.0;
  source_y_ = count > 0 ? sy / count : 0.0;
}

// The source: a group, or a well's clusters (one inlet cell each, with its perforation friction).
void FractureFlow::setupSource(Model& m, WetWhen when) {
  const std::string& source = params_.string("source");
  std::vector<std::string> names;
  for (std::size_t i = 0; i < m.clusters.size(); ++i)
    if (m.clusters[i].well == source) {
      names.push_back(m.clusters[i].name);
      cluster_index_.push_back(i);
    }
  well_mode_ = !names.empty();
  if (!well_mode_) {
    if (params_.has("height"))
      throw InputError(params_.place("height"), "fluid.height is for a well source (geometry.wells), and '" + source +
                                                    "' is no well with clusters");
    cavity_.setup(m, source, when, params_.place("source"));
    return;
  }
  if (!params_.has("height"))
    throw InputError(params_.where(), "fluid: the source '" + source + "' is a well of " +
                                          std::to_string(names.size()) +
                                          " clusters: give `height`, the fracture height over which its per-metre "
                                          "rates act, for the perforation friction");
  if (system_volume_ > 0.0)
    throw InputError(params_.place("system_volume"),
                     "fluid.system_volume: a well with clusters keeps no volume of its own (its fluid is in the "
                     "clusters' notches); give each cluster an `aperture` instead");
  height_ = params_.real("height");
  cavity_.setup(m, names, when, params_.place("source"));
  inlets_ = names.size();
  split_.resize(inlets_);
  const Params& perf = params_.block("perforation");
  for (std::size_t i = 0; i < inlets_; ++i) {
    const PerforationCluster& c = m.clusters[cluster_index_[i]];
    split_.coefficient[i] = PerforationSplit::friction(perf.real("fluid_density"), height_,
                                                       perf.real("discharge_coefficient"), c.perforations, c.diameter);
  }
  m.crack_cluster.assign(static_cast<std::size_t>(m.cracks.size()), -1);
}

// What `crackle check` prints of a stage: each cluster's perforation friction at an even split.
void FractureFlow::noteStage(Model& m) {
  if (!well_mode_) return;
  std::string text = "stage: well '" + params_.string("source") + "', " + std::to_string(inlets_) +
                     " clusters; perforation friction at an even split" +
                     (rate_control_ ? "" : " (under pressure control: of the rate per metre Q / k = 1e-3 m^2/s)") + ":";
  const double q = rate_control_ ? value_ / static_cast<double>(inlets_) : 1e-3;
  for (std::size_t i = 0; i < inlets_; ++i) {
    char part[160];
    std::snprintf(part, sizeof part, "%s %s %.3g MPa", i ? "," : "", m.clusters[cluster_index_[i]].name.c_str(),
                  split_.coefficient[i] * q * q * 1e-6);
    text += part;
  }
  m.notes.push_back(text);
}

// The cluster of each newly wet crack element, for the event detectors.
void FractureFlow::syncClusters(Model& m) {
  if (!well_mode_) return;
  const auto& wet = cavity_.wetList();
  for (; synced_ < wet.size(); ++synced_) {
    const int k = cavity_.cluster(wet[synced_]);
    const std::int32_t cluster = k >= 0 ? static_cast<std::int32_t>(cluster_index_[static_cast<std::size_t>(k)]) : -1;
    m.crack_cluster[static_cast<std::size_t>(wet[synced_])] = cluster;
    // Split: the part's detectors read the clusters of its own crack elements.
    if (ranks_.split())
      if (const Index l = ranks_.localCrack(wet[synced_]); l != kNone)
        part_->crack_cluster[static_cast<std::size_t>(l)] = cluster;
  }
}

// The regime (physics.md section 16) as a note `crackle check` prints, from the E' of the
// material `material` names (default: the scene's first).
void FractureFlow::noteRegime(Model& m) {
  // The material whose E' enters K_m: one of the scene's, by name.
  const MaterialGroup* mat = m.materials.empty() ? nullptr : &m.materials[0];
  if (const std::string& name = params_.string("material"); !name.empty()) {
    std::vector<std::string> known;
    mat = nullptr;
    for (const auto& g : m.materials) {
      known.push_back(g.name);
      if (g.name == name) mat = &g;
    }
    if (!mat) {
      const std::string near = didYouMean(name, known);
      std::string list;
      for (const auto& k : known) list += (list.empty() ? "" : ", ") + k;
      throw InputError(params_.place("material"), "fluid.material: no material '" + name + "'" +
                                                      (near.empty() ? "" : " (did you mean '" + near + "'?)") +
                                                      "; the scene's materials: " + list);
    }
  }
  // The regime (physics.md section 16): K_m = K' / (E'^3 mu' Q)^(1/4), K' = 4 sqrt(2/pi) sqrt(E' G_I).
  if (rate_control_) {
    if (params_.has("G_I") && mat) {
      const BulkLaw& law = *mat->law;
      const double rho = law.density(), G = rho * law.sWaveSpeed() * law.sWaveSpeed();
      const double lambda = rho * law.pWaveSpeed() * law.pWaveSpeed() - 2 * G;
      const double Ep = 4 * G * (lambda + G) / (lambda + 2 * G);
      const double Kp = 4 * std::sqrt(2 / std::numbers::pi) * std::sqrt(Ep * params_.real("G_I"));
      const double Km = Kp / std::pow(Ep * Ep * Ep * 12 * viscosity_ * value_, 0.25);
      char text[320];
      std::snprintf(
          text, sizeof text,
          "fluid regime: K_m = K' / (E'^3 mu' Q)^(1/4) = %.3g (E' %.3g Pa, K' %.3g Pa m^0.5, mu' %.3g Pa s, Q %.3g "
          "m^2/s): %s",
          Km, Ep, Kp, 12 * viscosity_, value_,
          Km < 1 ? "viscosity dominated, fracture_flow is the driver it needs"
                 : (Km > 4 ? "toughness dominated, the lumped `injection` gives the same fracture"
                           : "transitional: viscosity matters, fracture_flow"));
      m.notes.push_back(text);
      km_ = Km;
    } else {
      m.notes.push_back("fluid regime: give fluid.G_I (the rock's Mode I fracture energy) for K_m");
    }
  }
}

// The crack fields the driver writes: wet, its pressure, its aperture and the fluid it holds.
void FractureFlow::addFields(Model& m) {
  // The part's crack elements; split, the cells are the whole model's.
  const auto cell = [this, &m](Index c) { return cell_of_crack_[static_cast<std::size_t>(ranks_.crackOf(m, c))]; };
  m.fields.push_back({FieldSource::On::Crack, "wet", 1, [this, &m](std::vector<double>& out) {
                        for (Index c = 0; c < m.cracks.size(); ++c)
                          out[static_cast<std::size_t>(c)] = cavity_.isWet(ranks_.crackOf(m, c));
                      }});
  m.fields.push_back({FieldSource::On::Crack, "fluid_pressure", 1, [this, cell, &m](std::vector<double>& out) {
                        for (Index c = 0; c < m.cracks.size(); ++c) {
                          const int k = cell(c);
                          out[static_cast<std::size_t>(c)] = k >= 0 ? net_.pressure[static_cast<std::size_t>(k)] : 0.0;
                        }
                      }});
  m.fields.push_back({FieldSource::On::Crack, "fluid_aperture", 1, [this, cell, &m](std::vector<double>& out) {
                        for (Index c = 0; c < m.cracks.size(); ++c) {
                          const int k = cell(c);
                          out[static_cast<std::size_t>(c)] =
                              k >= static_cast<int>(inlets_)
                                  ? net_.volume[static_cast<std::size_t>(k)] / m.cracks.length0[c]
                                  : 0.0;
                        }
                      }});
  // Fluid held by each element beyond the well (volume at zero pressure; the well's is not an
  // element's), for balances.
  m.fields.push_back({FieldSource::On::Crack, "fluid_stored", 1, [this, cell, &m](std::vector<double>& out) {
                        for (Index c = 0; c < m.cracks.size(); ++c) {
                          const int k = cell(c);
                          out[static_cast<std::size_t>(c)] =
                              k >= static_cast<int>(inlets_) ? net_.stored[static_cast<std::size_t>(k)] : 0.0;
                        }
                      }});
}

bool FractureFlow::refusesAcrossRanks(Place& where, std::string& why) const {
  return SplitCavity::refusesWet(params_, where, why);
}

bool FractureFlow::setup(Model& part, RunContext& ctx) {
  const WetWhen when = params_.string("wet") == "opened" ? WetWhen::Opened : WetWhen::Broken;
  // Split: the whole model's network on every rank alike, its forces lent to the part's nodes.
  Model& m = ranks_.begin(part, ctx);
  setupSource(m, when);
  ranks_.start(cavity_);
  if (ranks_.split()) part.crack_cluster.assign(static_cast<std::size_t>(part.cracks.size()), -1);
  model_ = &m;
  part_ = &part;
  cell_of_crack_.assign(static_cast<std::size_t>(m.cracks.size()), -1);
  Index n_vertices = 0;
  for (Index v : m.nodes.vertex) n_vertices = std::max(n_vertices, v + 1);
  junction_of_vertex_.assign(static_cast<std::size_t>(n_vertices), -1);
  crack_of_.assign(inlets_, kNone);
  net_.resize(inlets_);
  net_.fixed[0] = rate_control_ || well_mode_ ? 0 : 1;
  wet_since_.assign(inlets_, 0.0);
  rebuildNetwork(m);
  measure(m);
  for (std::size_t i = 1; i < inlets_; ++i)
    if (!(net_.volume[i] > 0.0))
      throw InputError(params_.place("source"), "fluid: the notch of cluster '" + m.clusters[cluster_index_[i]].name +
                                                    "' starts with no volume: give it an `aperture`");
  if ((rate_control_ || well_mode_) && !(net_.volume[0] > 0.0))
    throw InputError(params_.place("source"),
                     "fluid: the well of '" + params_.string("source") +
                         "' starts with no volume, so rate control has nothing to fill; give the interface an "
                         "'aperture', or the driver a 'system_volume'");
  // What is wet at the start holds fluid at the start pressure (zero under rate control, and
  // behind a well's perforations).
  const double p0 = rate_control_ || well_mode_ ? 0.0 : value_ * history_(m.time);
  net_.pressure[0] = p0;
  for (std::size_t k = 0; k < net_.volume.size(); ++k) {
    net_.stored[k] = net_.volume[k] * (1.0 + p0 / bulk_modulus_);
    wet_since_[k] = m.time;
  }
  net_.updatePressures(bulk_modulus_);
  stored0_ = storedTotal();

  measureInletSprings(m);
  start_omega2_ = 0.0;
  if (rate_control_ || well_mode_)
    for (std::size_t i = 0; i < inlets_; ++i)
      start_omega2_ = std::max(start_omega2_, (bulk_modulus_ / net_.volume[i]) * inlet_omega2_[i]);
  for (std::size_t k = inlets_; k < net_.volume.size(); ++k) start_omega2_ = std::max(start_omega2_, cellOmega2(m, k));

  noteRegime(part);  // the part's materials have their laws
  noteStage(part);
  addFields(part);
  syncClusters(m);
  std::vector<std::string> columns;
  for (std::size_t i = 0; well_mode_ && i < inlets_; ++i) {
    const std::string& name = m.clusters[cluster_index_[i]].name;
    columns.push_back("rate_" + name + "_m2_s");
    columns.push_back("pressure_" + name + "_Pa");
  }
  record_.setup(part, ctx, columns);
  if (!ctx.out_dir.empty()) {
    profile_path_ = (std::filesystem::path(ctx.out_dir) / "fluid_profile.csv").string();
    profile_ = std::fopen(profile_path_.c_str(), "w");
    if (!profile_) throw std::runtime_error(profile_path_ + ": cannot write");
    std::fputs("time_s,element,x_m,y_m,distance_m,pressure_Pa,aperture_m,stored_m2\n", profile_);
  }
  record(part, true);
  return true;
}

// Cells after the well: the wet elements beyond the source's, in joining order; junctions at
// the mesh vertices they touch, the well a member where the vertex is the source's.
void FractureFlow::rebuildNetwork(const Model& m) {
  const auto& wet = cavity_.wetList();
  for (std::size_t w = static_cast<std::size_t>(cavity_.sourceCracks()) + crack_of_.size() - inlets_; w < wet.size();
       ++w) {
    const Index c = wet[w];
    cell_of_crack_[static_cast<std::size_t>(c)] = static_cast<int>(crack_of_.size());
    crack_of_.push_back(c);
    wet_since_.push_back(-1.0);
  }
  for (std::size_t i = 0; i < inlets_; ++i)
    for (Index k = inletBegin(i); k < inletEnd(i); ++k)
      cell_of_crack_[static_cast<std::size_t>(wet[static_cast<std::size_t>(k)])] = static_cast<int>(i);
  net_.resize(crack_of_.size());
  geometric_.resize(crack_of_.size(), 0.0);
  last_geometric_.resize(crack_of_.size(), std::numeric_limits<double>::quiet_NaN());
  last_pressure_.resize(crack_of_.size(), 0.0);
  // Junctions: number the vertices the cells touch, then their members.
  std::vector<Index> vertices;
  for (std::size_t k = inlets_; k < crack_of_.size(); ++k)
    for (Index v : m.cracks.vertex[crack_of_[k]]) {
      int& j = junction_of_vertex_[static_cast<std::size_t>(v)];
      if (j < 0) {
        j = static_cast<int>(vertices.size());
        vertices.push_back(v);
      }
    }
  std::vector<int>& start = net_.junction_start;
  start.assign(vertices.size() + 1, 0);
  for (std::size_t k = inlets_; k < crack_of_.size(); ++k)
    for (Index v : m.cracks.vertex[crack_of_[k]])
      ++start[static_cast<std::size_t>(junction_of_vertex_[static_cast<std::size_t>(v)]) + 1];
  for (std::size_t j = 0; j < vertices.size(); ++j)
    if (cavity_.sourceOf(vertices[j]) >= 0) ++start[j + 1];
  for (std::size_t j = 0; j < vertices.size(); ++j) start[j + 1] += start[j];
  net_.member_cell.assign(static_cast<std::size_t>(start.back()), -1);
  std::vector<int> fill(start.begin(), start.end() - 1);
  for (std::size_t j = 0; j < vertices.size(); ++j)
    if (const int inlet = cavity_.sourceOf(vertices[j]); inlet >= 0)
      net_.member_cell[static_cast<std::size_t>(fill[j]++)] = inlet;
  for (std::size_t k = inlets_; k < crack_of_.size(); ++k)
    for (Index v : m.cracks.vertex[crack_of_[k]]) {
      const std::size_t j = static_cast<std::size_t>(junction_of_vertex_[static_cast<std::size_t>(v)]);
      net_.member_cell[static_cast<std::size_t>(fill[j]++)] = static_cast<int>(k);
    }
  for (Index v : vertices) junction_of_vertex_[static_cast<std::size_t>(v)] = -1;  // clean for the next rebuild
}

void FractureFlow::measure(const Model& m) {
  for (std::size_t i = 0; i < inlets_; ++i) {
    double well = well_mode_ ? 0.0 : cavity_.sourceArea(m) + system_volume_;
    for (Index k = inletBegin(i); k < inletEnd(i); ++k)
      well += elementVolume(m, cavity_.wetList()[static_cast<std::size_t>(k)]);
    net_.volume[i] = std::max(well, 0.0);
    geometric_[i] = well;
    net_.half_conductance[i] = FlowNetwork::kInfinite;
  }
  for (std::size_t k = inlets_; k < crack_of_.size(); ++k) {
    const Index c = crack_of_[k];
    const double L = m.cracks.length0[c];
    const double a = std::max(elementVolume(m, c) / L, min_aperture_);
    net_.volume[k] = a * L;
    geometric_[k] = elementVolume(m, c);
    net_.half_conductance[k] = a * a * a / (6.0 * viscosity_ * L);  // a^3 / (12 mu (L/2))
  }
}

double FractureFlow::storedTotal() const {
  double s = 0.0;
  for (std::size_t k = 0; k < net_.stored.size(); ++k)
    if (!net_.fixed[k]) s += net_.stored[k];
  return s;
}

// An element full of fluid is a spring across its faces: dp = K dV / V, force p dV/dx, so its
// frequency is omega^2 = K / V sum |dV/dx_i|^2 / m_i over its four nodes (each face end carries
// half the face). Cells that hold less than their volume (p = 0) or sit at min_aperture have none.
double FractureFlow::cellOmega2(const Model& m, std::size_t k) const {
  if (net_.pressure[k] <= 0.0) return 0.0;
  const Index c = crack_of_[k];
  const double L = m.cracks.length0[c];
  if (elementVolume(m, c) < min_aperture_ * L) return 0.0;
  double sum = 0.0;
  for (Index n : m.cracks.nodes[c]) sum += 0.25 * L * L / m.nodes.mass[static_cast<std::size_t>(n)];
  return bulk_modulus_ / net_.volume[k] * sum;
}

double FractureFlow::stableTimeStep(const Model&, std::string& who) const {
  if (!(start_omega2_ > 0.0)) return std::numeric_limits<double>::infinity();
  char text[160];
  std::snprintf(text, sizeof text, "fluid in the network of '%s' (K_f %.3g Pa)", params_.string("source").c_str(),
                bulk_modulus_);
  who = text;
  return 2.0 / std::sqrt(start_omega2_);
}

void FractureFlow::addForces(Model& part) {
  ranks_.pullGeometry(part, cavity_);
  Model& m = ranks_.scope(part);
  measure(m);
  const double factor = history_(m.time);
  if (!rate_control_ && !well_mode_) net_.pressure[0] = value_ * factor;
  net_.updatePressures(bulk_modulus_);  // the pressures of the fluid stored by t_n in the geometry of t_n
  const double pw = wellPressure();
  ranks_.lendForces(cavity_);  // the pushes below touch the cavity's nodes only
  if (!well_mode_) cavity_.addSourceForces(m, pw);
  double omega2 = 0.0;
  for (std::size_t i = 0; i < inlets_; ++i) {
    const double p = net_.pressure[i];
    for (Index k = inletBegin(i); k < inletEnd(i); ++k)
      pushElement(m, cavity_.wetList()[static_cast<std::size_t>(k)], p);
    if (rate_control_ || well_mode_) omega2 = std::max(omega2, (bulk_modulus_ + p) / net_.volume[i] * inlet_omega2_[i]);
  }
  for (std::size_t k = inlets_; k < crack_of_.size(); ++k) {
    pushElement(m, crack_of_[k], net_.pressure[k]);
    omega2 = std::max(omega2, cellOmega2(m, k));
  }
  ranks_.returnForces(cavity_);
  // Work of the pressures on the faces, p dV of each cell's geometric volume, trapezoidal in
  // time (for the energy balance); a cell that just joined starts counting next step.
  for (std::size_t k = 0; k < crack_of_.size(); ++k) {
    if (!std::isnan(last_geometric_[k]))
      work_ += 0.5 * (net_.pressure[k] + last_pressure_[k]) * (geometric_[k] - last_geometric_[k]);
    last_geometric_[k] = geometric_[k];
    last_pressure_[k] = net_.pressure[k];
  }
  // A guard for what the start's estimate could not foresee (thin elements filling up): stop
  // with the cause rather than run on unstable.
  if (omega2 * m.dt * m.dt > 4.0) {
    char text[320];
    std::snprintf(text, sizeof text,
                  "fluid: at t = %.6g s the fluid in a crack element needs a step below %.3g s (the step is %.3g s); "
                  "lower time.safety or fluid_bulk_modulus, or raise min_aperture",
                  m.time, 2.0 / std::sqrt(omega2), m.dt);
    throw InstabilityError(text);
  }
  if (pw > max_p_) {
    max_p_ = pw;
    if (!grown_) {
      breakdown_p_ = pw;
      breakdown_t_ = m.time;
    }
  }
}

// The flow over the step, with the geometry and pressures addForces() took at t_n: its inflow
// enters the state of t_n+1. The kernel calls it right after addForces() (stage fluid_flow).
void FractureFlow::advanceFlow(Model& part) {
  const Model& m = ranks_.scope(part);
  rate_ = rate_control_ ? value_ * history_(m.time) : 0.0;
  const double drive = rate_control_ ? rate_ : value_ * history_(m.time);  // the well's rate or pressure
  const long n = well_mode_
                     ? net_.advance(m.dt, bulk_modulus_, -1, drive, 0.9, max_substeps_allowed_, &split_, rate_control_)
                     : net_.advance(m.dt, bulk_modulus_, rate_control_ ? 0 : -1, rate_, 0.9, max_substeps_allowed_);
  if (n < 0) throw InstabilityError(substepMessage(m));
  substeps_ += n;
  max_substeps_ = std::max(max_substeps_, n);
  ++steps_;
  if (well_mode_) {  // what the perforations passed, so that the balance closes exactly
    const double before = injected_;
    injected_ = 0.0;
    for (double v : split_.injected) injected_ += v;
    if (!rate_control_) rate_ = m.dt > 0 ? (injected_ - before) / m.dt : 0.0;
  } else if (rate_control_) {
    injected_ += rate_ * m.dt;
  } else {
    const double before = injected_;
    injected_ = net_.boundaryInflow();
    rate_ = m.dt > 0 ? (injected_ - before) / m.dt : 0.0;
  }
  // Carter: each face of an element loses C_L / sqrt(t - t_0) from when fluid reached it; over
  // the step 2 C_L L * 2 (sqrt(t + dt - t_0) - sqrt(t - t_0)), at most what it holds.
  for (std::size_t k = inlets_; k < crack_of_.size(); ++k) {
    if (wet_since_[k] < 0.0) {
      if (net_.stored[k] > 0.0) wet_since_[k] = m.time;
      else continue;
    }
    if (leak_coefficient_ <= 0.0) continue;
    const double L = m.cracks.length0[crack_of_[k]];
    const double t0 = wet_since_[k];
    const double loss = std::min(
        net_.stored[k], 4.0 * leak_coefficient_ * L * (std::sqrt(m.time + m.dt - t0) - std::sqrt(m.time - t0)));
    net_.stored[k] -= loss;
    leaked_ += loss;
  }
}

// Why the flow cannot keep up: the sub-steps it needs, and the cell (the well or a crack element)
// whose conductance and storage set its stable limit.
std::string FractureFlow::substepMessage(const Model& m) const {
  const std::size_t k = net_.limitingCell();
  char cell[256];
  if (k < inlets_ || k >= crack_of_.size()) {
    std::snprintf(cell, sizeof cell, "the well of '%s' (volume %.3g m^2)", params_.string("source").c_str(),
                  net_.volume[0]);
  } else {
    const Index c = crack_of_[k];
    const auto [a1, a2, b1, b2] = m.cracks.nodes[c];
    (void)b1;
    (void)b2;
    const double L = m.cracks.length0[c];
    std::snprintf(cell, sizeof cell, "crack element %ld at (%.4g, %.4g) m (hydraulic aperture %.3g m, length %.3g m)",
                  static_cast<long>(c), 0.5 * (m.nodes.X[a1] + m.nodes.X[a2]), 0.5 * (m.nodes.Y[a1] + m.nodes.Y[a2]),
                  net_.volume[k] / L, L);
  }
  char text[768];
  std::snprintf(text, sizeof text,
                "fluid (fracture_flow from '%s'): at t = %.6g s the flow needs %.3g sub-steps in one step of %.3g s, "
                "more than fluid.max_substeps = %ld; the fastest cell is %s, with viscosity %.3g Pa s, min_aperture "
                "%.3g m and K_f %.3g Pa: raise the viscosity or lower min_aperture or fluid_bulk_modulus if they are "
                "not what you meant, or raise max_substeps",
                params_.string("source").c_str(), m.time, net_.neededSubsteps(), m.dt, max_substeps_allowed_, cell,
                viscosity_, min_aperture_, bulk_modulus_);
  return text;
}

void FractureFlow::afterStep(Model& part, RunContext& ctx) {
  record_.schedule(ctx);
  if (!profile_scheduled_) {
    next_profile_ = ctx.output_every > 0.0 ? 0.0 : std::numeric_limits<double>::infinity();
    profile_scheduled_ = true;
  }
  const std::vector<Index>* broke = ranks_.brokeThisStep(ctx);
  ranks_.pullGeometry(part, cavity_);
  Model& m = ranks_.scope(part);
  double joined_volume = 0.0;
  Index joined_broken = 0;
  const Index joined = cavity_.grow(m, joined_volume, joined_broken);
  if (joined > 0) {
    rebuildNetwork(m);
    syncClusters(m);
  }
  if (joined_broken > 0) grown_ = true;
  if (!grown_ && broke)
    for (Index e : *broke) grown_ = grown_ || cavity_.isWet(e);
  record(part, joined > 0);
  if (profile_ && m.time >= next_profile_ - 1e-9 * ctx.output_every) {
    writeProfile(m);
    next_profile_ = ctx.output_every * (std::floor(m.time / ctx.output_every + 1e-9) + 1.0);
  }
}

void FractureFlow::record(Model& part, bool force) {
  if (!record_.due(part.time, force)) return;
  // The state after the step: the pressures of the fluid now stored in the geometry now.
  const Model& m = ranks_.scope(part);
  measure(m);
  net_.updatePressures(bulk_modulus_);
  double v = 0.0;
  for (double x : net_.volume) v += x;
  // Relative to what crossed the well (under pressure control fluid may flow back out).
  if (injected_ != 0.0)
    balance_error_ =
        std::max(balance_error_, std::abs(injected_ - (storedTotal() - stored0_) - leaked_) / std::abs(injected_));
  record_.write(part, {m.time, wellPressure(), rate_, injected_, v, cavity_.wetElements()}, clusterColumns());
}

// Per cluster of a well: its rate in the last flow sub-step and the inlet pressure that rate
// balanced (the inlet cell's at the sub-step's end; the mechanical step since moves it a little).
std::vector<double> FractureFlow::clusterColumns() const {
  std::vector<double> out;
  for (std::size_t i = 0; well_mode_ && i < inlets_; ++i) {
    out.push_back(split_.rate[i]);
    out.push_back(split_.inlet_pressure[i]);
  }
  return out;
}

// fluid.clusters of summary.json: what each took, its largest rate, its inlet's pressure, and the
// length of its wet fracture (its crack elements that its fluid reached first, the notch's too).
nlohmann::json FractureFlow::clusterSummary(const Model& m) const {
  std::vector<double> length(inlets_, 0.0);
  for (Index c : cavity_.wetList())
    if (const int k = cavity_.cluster(c); k >= 0) length[static_cast<std::size_t>(k)] += m.cracks.length0[c];
  double total = 0.0;
  for (double v : split_.injected) total += v;
  nlohmann::json list = nlohmann::json::array();
  for (std::size_t i = 0; i < inlets_; ++i)
    list.push_back({{"name", m.clusters[cluster_index_[i]].name},
                    {"volume_m2", split_.injected[i]},
                    {"share", total != 0.0 ? split_.injected[i] / total : 0.0},
                    {"max_rate_m2_s", split_.max_rate[i]},
                    {"final_rate_m2_s", split_.rate[i]},
                    {"final_pressure_Pa", net_.pressure[i]},
                    {"perforation_friction_Pa_s2_m4", split_.coefficient[i]},
                    {"fracture_length_m", length[i]}});
  return list;
}

void FractureFlow::writeProfile(const Model& m) {
  for (std::size_t k = inlets_; k < crack_of_.size(); ++k) {
    const Index c = crack_of_[k];
    const auto [a1, a2, b1, b2] = m.cracks.nodes[c];
    (void)b1;
    (void)b2;
    const double x = 0.5 * (m.nodes.X[a1] + m.nodes.X[a2]), y = 0.5 * (m.nodes.Y[a1] + m.nodes.Y[a2]);
    std::fprintf(profile_, "%.10g,%ld,%.10g,%.10g,%.10g,%.10g,%.10g,%.10g\n", m.time, static_cast<long>(c), x, y,
                 std::hypot(x - source_x_, y - source_y_), net_.pressure[k], net_.volume[k] / m.cracks.length0[c],
                 net_.stored[k]);
  }
  std::fflush(profile_);
  ++profiles_;
}

void FractureFlow::finish(Model& part, RunContext&, nlohmann::json& summary) {
  if (record_.lastTime(part) < part.time) record(part, true);
  const Model& m = ranks_.scope(part);
  record_.close();
  if (profile_) std::fclose(profile_);
  profile_ = nullptr;
  double v = 0.0;
  for (double x : net_.volume) v += x;
  nlohmann::json f = {
      {"type", kType},
      {"control", rate_control_ ? "rate" : "pressure"},
      {"source", params_.string("source")},
      {"breakdown_pressure_Pa", grown_ ? nlohmann::json(breakdown_p_) : nlohmann::json()},
      {"breakdown_time_s", grown_ ? nlohmann::json(breakdown_t_) : nlohmann::json()},
      {"max_pressure_Pa", max_p_},
      {"final_pressure_Pa", wellPressure()},
      {"injected_m2", injected_},
      {"stored_m2", storedTotal() - stored0_},
      {"leaked_m2", leaked_},
      {"cavity_m2", v},
      {"wet_elements", cavity_.wetElements()},
      {"flow_cells", static_cast<long>(crack_of_.size())},
      {"volume_balance_error", injected_ != 0.0 ? nlohmann::json(balance_error_) : nlohmann::json()},
      {"flow_substeps", substeps_},
      {"flow_substeps_max_per_step", max_substeps_},
      {"flow_substeps_per_step", steps_ > 0 ? static_cast<double>(substeps_) / static_cast<double>(steps_) : 0.0},
      {"K_m", km_ > 0.0 ? nlohmann::json(km_) : nlohmann::json()},
      {"work_J_per_m", work_},
      {"records", record_.records()},
      {"profiles", profiles_}};
  if (record_.writesFile()) f["file"] = "fluid_pressure.csv";
  if (profiles_ > 0) f["profile_file"] = "fluid_profile.csv";
  if (well_mode_) {
    f["height_m"] = height_;
    f["clusters"] = clusterSummary(m);
  }
  if (injected_ == 0.0) f["volume_balance_note"] = "nothing was injected: no balance to measure";
  // The wet elements each rank owns: a network across a border of the split has two or more.
  if (ranks_.split()) f["wet_elements_by_rank"] = ranks_.wetByRank(cavity_);
  summary["fluid"] = f;
}

template <class Self, class Visit>
void FractureFlow::stateFields(Self& self, Visit&& visit) {
  const long cells = static_cast<long>(self.crack_of_.size());
  FlowNetwork::stateFields(self.net_, visit, cells);
  visit("wet_since", self.wet_since_, cells);
  visit("last_geometric", self.last_geometric_, cells);
  visit("last_pressure", self.last_pressure_, cells);
  visit("injected", self.injected_);
  visit("leaked", self.leaked_);
  visit("stored0", self.stored0_);
  visit("rate", self.rate_);
  visit("work", self.work_);
  visit("breakdown_pressure", self.breakdown_p_);
  visit("breakdown_time", self.breakdown_t_);
  visit("max_pressure", self.max_p_);
  visit("balance_error", self.balance_error_);
  visit("next_profile", self.next_profile_);
  visit("substeps", self.substeps_);
  visit("max_substeps", self.max_substeps_);
  visit("steps", self.steps_);
  visit("profiles", self.profiles_);
  visit("grown", self.grown_);
  visit("profile_scheduled", self.profile_scheduled_);
  if (self.well_mode_) {
    const long k = static_cast<long>(self.inlets_);
    visit("well_pressure", self.split_.well_pressure);
    visit("cluster_rate", self.split_.rate, k);
    visit("cluster_inlet_pressure", self.split_.inlet_pressure, k);
    visit("cluster_injected", self.split_.injected, k);
    visit("cluster_max_rate", self.split_.max_rate, k);
  }
  visit.file("fluid_profile_csv", self.profile_, self.profile_path_);
}

void FractureFlow::saveState(StateWriter& w) const {
  cavity_.save(w);
  stateFields(*this, SaveFields{w});
  record_.save(w);
}

void FractureFlow::loadState(StateReader& r) {
  cavity_.load(r);
  // The cells again, in the wet list's (joining) order: the same numbering as when saved.
  crack_of_.assign(inlets_, kNone);
  wet_since_.assign(inlets_, 0.0);
  std::fill(cell_of_crack_.begin(), cell_of_crack_.end(), -1);
  geometric_.clear();
  last_geometric_.clear();
  last_pressure_.clear();
  rebuildNetwork(*model_);
  synced_ = 0;
  syncClusters(*model_);
  stateFields(*this, LoadFields{r});
  record_.load(r);
  ranks_.afterLoad(cavity_);
}

}  // namespace crackle::fluid
