#pragma once
// Detection and location from traces: STA/LTA picks, their association into events across the
// receivers, and a grid-search location with one P-wave speed (docs/seismograms.md).
#include <cstddef>
#include <vector>

namespace crackle::geophones {

struct StaLtaOptions {
  double sta = 10e-6, lta = 100e-6;  // window lengths (s)
  double on = 4.0, off = 1.5;        // trigger and detrigger ratios
  double floor = 1e-4;               // water level of the LTA, relative to the trace's largest energy
};

// Onset times (s) of the triggers of one trace: the characteristic function is the energy
// v_x^2 + v_y^2 sampled every dt from t0; STA and LTA are the means over the last sta and the
// lta before it. A pick is the first sample whose ratio reaches `on`; the trace then re-arms when
// the ratio falls below `off`.
std::vector<double> staLtaPicks(const std::vector<double>& energy, double t0, double dt, const StaLtaOptions& o);

struct Pick {
  std::size_t receiver;
  double time;
};
struct Location {
  double x = 0, y = 0, time = 0;  // source place and origin time
  double rms = 0;                 // of the arrival-time residuals (s)
  std::vector<Pick> picks;
};

// Groups picks (all receivers) into events: from the earliest unused pick, the first pick of each
// receiver within `span` (the largest travel time across the array) after it; a group with at
// least `min_stations` receivers is located by a grid search over [x0, x1] x [y0, y1] with spacing
// `h`, refined once around the best node at h / 10: the origin time at a node is the mean of
// t_i - d_i / c, and the node with the least squared residuals wins.
std::vector<Location> locate(const std::vector<Pick>& picks, const std::vector<double>& rx,
                             const std::vector<double>& ry, double c, double span, std::size_t min_stations,
                             const double box[4], double h);

}  // namespace crackle::geophones
