#include "picking.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace crackle::geophones {

std::vector<double> staLtaPicks(const std::vector<double>& e, double t0, double dt, const StaLtaOptions& o) {
  std::vector<double> picks;
  const std::size_t ns = std::max<std::size_t>(1, static_cast<std::size_t>(std::lround(o.sta / dt)));
  const std::size_t nl = std::max<std::size_t>(1, static_cast<std::size_t>(std::lround(o.lta / dt)));
  if (e.size() < ns + 1) return picks;
  const double peak = *std::max_element(e.begin(), e.end());
  if (!(peak > 0.0)) return picks;
  const double water = o.floor * peak;
  // Prefix sums: windows as differences, O(n).
  std::vector<double> sum(e.size() + 1, 0.0);
  for (std::size_t i = 0; i < e.size(); ++i) sum[i + 1] = sum[i] + e[i];
  bool armed = true;
  for (std::size_t i = ns; i < e.size(); ++i) {
    const double sta = (sum[i + 1] - sum[i + 1 - ns]) / static_cast<double>(ns);
    const std::size_t lta_end = i + 1 - ns, lta_begin = lta_end > nl ? lta_end - nl : 0;
    const double lta =
        lta_end > lta_begin ? (sum[lta_end] - sum[lta_begin]) / static_cast<double>(lta_end - lta_begin) : 0.0;
    const double ratio = sta / std::max(lta, water);
    if (armed && ratio >= o.on) {
      // The onset: the first sample of the STA window above the water level.
      std::size_t k = i + 1 - ns;
      while (k < i && e[k] < water) ++k;
      picks.push_back(t0 + static_cast<double>(k) * dt);
      armed = false;
    } else if (!armed && ratio < o.off) {
      armed = true;
    }
  }
  return picks;
}

namespace {
// Squared residuals and origin time of the picks for a source at (x, y).
double misfit(const std::vector<Pick>& p, const std::vector<double>& rx, const std::vector<double>& ry, double c,
              double x, double y, double& t0) {
  double mean = 0.0;
  for (const Pick& k : p) mean += k.time - std::hypot(rx[k.receiver] - x, ry[k.receiver] - y) / c;
  mean /= static_cast<double>(p.size());
  double s = 0.0;
  for (const Pick& k : p) {
    const double r = k.time - std::hypot(rx[k.receiver] - x, ry[k.receiver] - y) / c - mean;
    s += r * r;
  }
  t0 = mean;
  return s;
}

void search(Location& loc, const std::vector<double>& rx, const std::vector<double>& ry, double c, double x0, double x1,
            double y0, double y1, double h) {
  double best = std::numeric_limits<double>::infinity();
  const long nx = static_cast<long>(std::ceil((x1 - x0) / h)), ny = static_cast<long>(std::ceil((y1 - y0) / h));
  for (long i = 0; i <= nx; ++i)
    for (long j = 0; j <= ny; ++j) {
      const double x = std::min(x1, x0 + static_cast<double>(i) * h), y = std::min(y1, y0 + static_cast<double>(j) * h);
      double t0;
      const double s = misfit(loc.picks, rx, ry, c, x, y, t0);
      if (s < best) {
        best = s;
        loc.x = x;
        loc.y = y;
        loc.time = t0;
      }
    }
  loc.rms = std::sqrt(best / static_cast<double>(loc.picks.size()));
}
}  // namespace

std::vector<Location> locate(const std::vector<Pick>& picks_in, const std::vector<double>& rx,
                             const std::vector<double>& ry, double c, double span, std::size_t min_stations,
                             const double box[4], double h) {
  std::vector<Pick> picks = picks_in;
  std::stable_sort(picks.begin(), picks.end(), [](const Pick& a, const Pick& b) { return a.time < b.time; });
  std::vector<char> used(picks.size(), 0);
  std::vector<Location> out;
  for (std::size_t i = 0; i < picks.size(); ++i) {
    if (used[i]) continue;
    Location loc;
    std::vector<char> has(rx.size(), 0);
    std::vector<std::size_t> members;
    for (std::size_t j = i; j < picks.size() && picks[j].time - picks[i].time <= span; ++j)
      if (!used[j] && !has[picks[j].receiver]) {
        has[picks[j].receiver] = 1;
        members.push_back(j);
      }
    if (members.size() < min_stations) {
      used[i] = 1;  // too few receivers saw it: no event
      continue;
    }
    for (std::size_t j : members) {
      used[j] = 1;
      loc.picks.push_back(picks[j]);
    }
    search(loc, rx, ry, c, box[0], box[2], box[1], box[3], h);
    search(loc, rx, ry, c, std::max(box[0], loc.x - h), std::min(box[2], loc.x + h), std::max(box[1], loc.y - h),
           std::min(box[3], loc.y + h), 0.1 * h);
    out.push_back(std::move(loc));
  }
  return out;
}

}  // namespace crackle::geophones
