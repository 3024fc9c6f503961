#pragma once
// Post-processing of a microseismic catalogue: a pipeline of post-processor plugins, and the
// statistics they are made of (diffusion KDE, b-value, correlation dimension, clustering).
// (Owned by the microseismicity work; postProcessRun is what `crackle run` and `crackle post`
// call.) Formulas: docs/physics.md sections 12 to 15; choices: docs/microseismicity.md.
#include <cstddef>
#include <functional>
#include <nlohmann/json_fwd.hpp>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "crackle/catalog.hpp"

namespace YAML {
class Node;
}

namespace crackle {

// Post-processes a finished run folder (its events.csv, summary.json, results) with the
// pipeline `pipeline` (a YAML sequence of {name, type, ...}; a null node means the default
// pipeline), written to `out_dir`. `file` names where the pipeline came from, for messages.
// Returns the `post` object of summary.json, and fills `clustered_count` when clustering ran.
// When out_dir is run_dir and the run has a results.h5, its /events group is (re)written.
nlohmann::json postProcessRun(const std::string& run_dir, const YAML::Node& pipeline, const std::string& file,
                              const std::string& out_dir, long& clustered_count);

// An external or simulated catalogue (PostRunStage::catalog): read with the mapping `catalog`
// of `file` (null: the default columns), post-processed by `pipeline` into the folder out_dir()
// gives once it is read; returns summary.json: source, rows, events, dimensions, skipped rows,
// duplicates, the columns' bytes (`catalogue_bytes`), `post` and the clustered events' count.
nlohmann::json postProcessCatalog(const std::string& csv, const YAML::Node& catalog, const YAML::Node& pipeline,
                                  const std::string& file, const std::function<std::string()>& out_dir);

// --- Diffusion KDE (Botev, Grotowski, Kroese 2010) ---------------------------------------
// t - xi(t), the fixed-point map of physics.md section 13, with I_k = k^2, A_k = a_k^2.
double kdeFixedPointResidual(double t, double n_data, std::span<const double> I, std::span<const double> A);

struct KdeResult {
  double grid_min = 0, grid_max = 0;  // grid range [min - R/2, max + R/2]
  std::vector<double> centres;        // 2^k bin centres
  std::vector<double> density;        // integrates to 1 over the grid
  double t_star = 0;                  // dimensionless (grid range = 1)
  double bandwidth = 0;               // in data units
  bool fallback = false;              // no root of t = xi(t): Silverman's rule was used
  std::vector<std::size_t> minima;    // bins of the accepted local minima, ascending
};
// `grid_power` k (2^k bins). A local minimum divides only if it lies below (1 - min_depth)
// times the peaks on both sides (round-off dips near a flat top do not). Fewer than two
// distinct values: one bin, no minima.
KdeResult diffusionKde(std::span<const double> data, int grid_power = 14, double min_depth = 1e-6);
// Cluster index (0, 1, ...) of each datum: the number of accepted minima below its bin,
// renumbered so that only clusters holding data count.
std::vector<long> splitAtMinima(const KdeResult& kde, std::span<const double> data);

// --- b-value (physics.md section 14) -----------------------------------------------------
struct BValueOptions {
  double bin = 0.1;                // > 0; magnitudes are rounded to this grid first
  std::string method = "utsu";     // "utsu" (Aki-Utsu) or "tinti_mulargia"
  std::string mc_method = "maxc";  // "maxc", "gft", "mbs" or "fixed"
  double mc_correction = 0.0;      // added to the MAXC estimate (0 as the seed)
  double mc_fixed = 0.0;           // for "fixed"
  double gft_level = 90.0;         // percent of the FMD a GR fit must explain (then 95 fallback order)
  double mbs_window = 0.5;         // magnitude span averaged by MBS
  long min_events = 10;            // fewer above Mc: InputError
};
// The most FMD bins bValue works over ((max - min) / bin + 1); more is an InputError.
inline constexpr long kMaxBins = 10000;
struct BValueResult {
  double b = 0, sigma_b = 0, sigma_b_aki = 0, a = 0, mc = 0, mean = 0;
  long n = 0;
  std::string method, mc_method;
  double gft_residual = 0;            // percent explained at the chosen Mc (gft)
  std::vector<double> bin_magnitude;  // FMD: bin centres, ascending
  std::vector<long> bin_count;        // non-cumulative counts
};
double roundToBin(double m, double bin);
// Mc by maximum curvature: the centre of the most populated bin, plus the correction.
double mcMaxCurvature(std::span<const double> binned, double bin, double correction);
// The estimator alone, over the magnitudes >= mc (binned ones).
double bMaxLikelihood(std::span<const double> binned, double mc, double bin, const std::string& method);
// Not estimable (InputError, which a pipeline records as the entry's "error"): fewer than
// min_events at or above Mc, or all of them in Mc's bin (no spread), or more than kMaxBins bins.
BValueResult bValue(std::span<const double> magnitudes, const BValueOptions& options);

// --- Correlation dimension (physics.md section 15) ---------------------------------------
struct CorrelationIntegral {
  std::vector<double> r, C;  // ascending radii, C(r) over distinct pairs
  long n_points = 0;         // points used (after deterministic subsampling)
  long n_pairs = 0;
  int dimensions = 2;
};
// Pairs over `n_radii` log-spaced radii from the smallest positive to the largest distance.
// Above `max_points`, a seeded Fisher-Yates sample of that many points is used.
CorrelationIntegral correlationIntegral(std::span<const double> x, std::span<const double> y, std::span<const double> z,
                                        int n_radii = 60, long max_points = 20000);
struct DValueOptions {
  std::optional<double> r_min, r_max;  // given range; else the automatic rule
  long min_pairs = 100;                // automatic: r_min where this many pairs lie below
  double c_max = 0.1;                  // automatic: r_max where C reaches this
};
struct DValueResult {
  double D = 0, r_min = 0, r_max = 0, r2 = 0, intercept = 0;
  long n_pairs = 0, n_fit = 0;
  bool automatic = true;
  CorrelationIntegral ci;
};
DValueResult dValue(const CorrelationIntegral& ci, const DValueOptions& options);

// --- Clustering into equivalent events (physics.md section 12) ---------------------------
// Connected components of events whose crack elements share a mesh vertex. Ids 0, 1, ...
// in the order of each fracture's first event; an event without vertices is its own fracture.
std::vector<long> spatialClusters(const Catalog& events);

struct TemporalOptions {
  std::string method = "kde";  // "kde" or "fixed"
  double resolution = 0.0;     // fixed: breaks closer than this (s) join one cluster
  int grid_power = 14;
  double min_depth = 1e-6;
};
// Cluster index per event of one fracture (times in any order). `kde` receives the density
// when method is "kde" and the fracture has at least two distinct times.
std::vector<long> temporalClusters(std::span<const double> times, const TemporalOptions& options,
                                   KdeResult* kde = nullptr);

struct EquivalentEvents {
  Catalog events;  // time t1, first element's place, summed energy, ...
  std::vector<long> n_elements;
  std::vector<double> t_end, speed;               // speed = summed length / (t2 - t1); NaN for one element
  std::vector<std::vector<std::size_t>> members;  // rows of the raw catalogue, in time order
};
// One equivalent event per (fracture, segment) pair, ordered by time.
EquivalentEvents equivalentEvents(const Catalog& raw, std::span<const long> fracture, std::span<const long> segment);
void writeClusteredCsv(const std::string& path, const EquivalentEvents& clustered);

}  // namespace crackle
