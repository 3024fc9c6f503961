#include "geophones.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <limits>
#include <nlohmann/json.hpp>
#include <sstream>

#include "crackle/bulk_law.hpp"
#include "crackle/catalog.hpp"
#include "crackle/communicator.hpp"
#include "crackle/error.hpp"
#include "crackle/state.hpp"
#include "miniseed.hpp"

#include <libmseed.h>

namespace crackle::geophones {

std::string Geophones::doc() {
  return "Records the velocity (or acceleration) at receiver points, interpolated linearly in the triangle "
         "holding each in the reference configuration, every `every` seconds (linear in time between steps), into "
         "results.h5 /series/geophones (time_s, then <station>_x, <station>_y) and one miniSEED file per receiver "
         "and component (geophones/NET.STA.LOC.CHA.mseed, float64): what geophones cemented at those points record.";
}

ParamSpec Geophones::validParams() {
  ParamSpec s(doc());
  ParamSpec receiver;
  receiver.realListRequired("at", "m", "receiver position [x, y]").size(2);
  receiver.string("station", "", "SEED station code (5 characters at most); default <station_prefix><number>");
  s.blockList("receivers", receiver, "receivers one by one: [{at: [x, y], station: S1}, ...]");
  ParamSpec line;
  line.realListRequired("from", "m", "first receiver [x, y]").size(2);
  line.realListRequired("to", "m", "last receiver [x, y]").size(2);
  line.integer("count", 2,
               "receivers evenly spaced from `from` to `to`; at most 10000 (each writes two miniSEED files and "
               "two columns of the record)")
      .atLeast(2)
      .atMost(10000);
  s.block("line", line, "a line of receivers, numbered after the listed ones");
  s.choice("quantity", "velocity", {"velocity", "acceleration"}, "recorded nodal quantity (m/s or m/s^2)");
  s.realRequired("every", "s", "sample interval (the miniSEED sample rate is its inverse)").above(0.0);
  s.string("network", "XX", "SEED network code (2 characters at most)");
  s.string("station_prefix", "G", "station codes of receivers without one: prefix and number (G001, ...)");
  s.string("location", "", "SEED location code (2 characters at most)");
  s.string("start_time", "2000-01-01T00:00:00", "UTC date and time of model time 0 in the miniSEED headers");
  return s;
}

Geophones::Geophones(const Params& p)
    : p_(p), acceleration_(p.string("quantity") == "acceleration"), every_(p.real("every")) {
  if (p.has("receivers"))
    for (const Params& r : p.blocks("receivers"))
      receivers_.push_back({r.realList("at")[0], r.realList("at")[1], r.string("station")});
  if (p.has("line")) {
    const Params& l = p.block("line");
    const auto &a = l.realList("from"), &b = l.realList("to");
    const long n = l.integer("count");
    for (long k = 0; k < n; ++k) {
      const double f = static_cast<double>(k) / static_cast<double>(n - 1);
      receivers_.push_back({a[0] + f * (b[0] - a[0]), a[1] + f * (b[1] - a[1]), ""});
    }
  }
  if (receivers_.empty()) throw InputError(p.where(), "geophones: no receivers (give 'receivers' or 'line')");
  // SEED codes are ASCII letters and digits: they go into the miniSEED headers and file names.
  const auto require_seed_code = [](const std::string& code, const Place& place, const std::string& what) {
    for (unsigned char c : code)
      if (!std::isalnum(c) || c > 127)
        throw InputError(place, "geophones: " + what + " '" + code +
                                    "' is not a SEED code: ASCII letters and digits only (it goes into the miniSEED "
                                    "headers and file names)");
  };
  if (p.has("receivers"))
    for (const Params& r : p.blocks("receivers"))
      require_seed_code(r.string("station"), r.place("station"), r.dottedPath() + ".station");
  require_seed_code(p.string("station_prefix"), p.place("station_prefix"), "station_prefix");
  require_seed_code(p.string("network"), p.place("network"), "network");
  require_seed_code(p.string("location"), p.place("location"), "location");
  std::size_t unnamed = 0;
  for (std::size_t i = 0; i < receivers_.size(); ++i) {
    std::string& s = receivers_[i].station;
    if (s.empty()) {
      char number[24];
      std::snprintf(number, sizeof number, "%03zu", ++unnamed);
      s = p.string("station_prefix") + number;
    }
    for (std::size_t j = 0; j < i; ++j)
      if (receivers_[j].station == s)
        throw InputError(p.place(p.has("receivers") ? "receivers" : "line"),
                         "geophones: two receivers named '" + s + "' (their traces would share a file)");
    if (s.size() > 5)
      throw InputError(p.place(p.has("receivers") ? "receivers" : "station_prefix"),
                       "geophones: station code '" + s + "' is longer than 5 characters");
  }
  if (p.string("network").size() > 2)
    throw InputError(p.place("network"), "geophones: network code longer than 2 characters");
  if (p.string("location").size() > 2)
    throw InputError(p.place("location"), "geophones: location code longer than 2 characters");
  if (ms_timestr2hptime(const_cast<char*>(p.string("start_time").c_str())) == HPTERROR)
    throw InputError(p.place("start_time"),
                     "geophones: start_time '" + p.string("start_time") + "' is not YYYY-MM-DDTHH:MM:SS[.ffffff]");
}

bool Geophones::setup(Model& m, RunContext& ctx) {
  comm_ = ctx.comm;
  const Nodes& n = m.nodes;
  const Partition& part = m.partition;
  for (Receiver& r : receivers_) {
    // The first triangle (in the whole model's order) that holds the receiver; on a split run the
    // rank that owns it samples it.
    double first = std::numeric_limits<double>::infinity();
    for (Index t = 0; t < m.triangles.size(); ++t) {
      const double whole = part.split() ? part.triangle_global[t] : t;
      if (whole >= first) continue;
      const auto& tri = m.triangles.nodes[t];
      const double x0 = n.X[tri[0]], y0 = n.Y[tri[0]];
      const double ax = n.X[tri[1]] - x0, ay = n.Y[tri[1]] - y0, bx = n.X[tri[2]] - x0, by = n.Y[tri[2]] - y0;
      const double det = ax * by - ay * bx;
      const double px = r.x - x0, py = r.y - y0;
      const double l1 = (px * by - py * bx) / det, l2 = (ax * py - ay * px) / det, l0 = 1.0 - l1 - l2;
      const double tol = -1e-12;
      if (l0 >= tol && l1 >= tol && l2 >= tol) {
        r.nodes = tri;
        r.triangle = t;
        r.weights = {l0, l1, l2};
        first = whole;
      }
    }
    double everywhere = first;
    if (comm_) comm_->min(&everywhere, 1);
    if (!std::isfinite(everywhere)) {
      std::ostringstream s;
      s << "geophones: receiver " << r.station << " at (" << r.x << ", " << r.y
        << ") m lies in no triangle of the mesh";
      throw InputError(p_.where(), s.str());
    }
    if (first != everywhere || (part.split() && !part.triangle_owned[r.triangle])) r.triangle = kNone;
  }
  std::vector<std::string> columns{"time_s"};
  for (const Receiver& r : receivers_) {
    columns.push_back(r.station + "_x");
    columns.push_back(r.station + "_y");
  }
  series_ = m.series.size();
  m.series.push_back({"geophones", columns, {}});
  // The whole record's memory up front (up to 256 MiB), so that the time loop does not grow it.
  if (ctx.end_time > m.time) {
    const double samples = std::ceil((ctx.end_time - m.time) / every_) + 2.0;
    m.series.back().rows.reserve(
        static_cast<std::size_t>(std::min(samples * static_cast<double>(columns.size()), 32.0 * 1024 * 1024)));
  }
  // Where the receivers are and the P-wave speed of the rock around each, for locating sources
  // from the traces (waveform_location).
  TimeSeries where{"geophone_receivers", {"x_m", "y_m", "p_wave_speed_m_s"}, {}};
  std::vector<double> speed(receivers_.size(), -0.0);  // summed over the ranks: exact
  for (std::size_t i = 0; i < receivers_.size(); ++i) {
    const Index t = receivers_[i].triangle;
    const BulkLaw* law = m.materials.empty() || t == kNone ? nullptr : m.materials[m.triangles.material[t]].law;
    if (t != kNone) speed[i] = law ? law->pWaveSpeed() : kNaN;
  }
  if (comm_ && !speed.empty()) comm_->sum(speed.data(), static_cast<int>(speed.size()));
  for (std::size_t i = 0; i < receivers_.size(); ++i)
    where.rows.insert(where.rows.end(), {receivers_[i].x, receivers_[i].y, speed[i]});
  m.series.push_back(std::move(where));
  const std::size_t k = 2 * receivers_.size();
  now_.assign(k, 0.0);
  last_.assign(k, 0.0);
  velocity_last_.assign(k, 0.0);
  // The state the run starts from: its velocities (an acceleration of 0 before the first step).
  sample(m, acceleration_ ? velocity_last_ : last_);
  t_last_ = m.time;
  next_sample_ = static_cast<long>(std::ceil(m.time / every_ - 1e-9));
  return true;
}

void Geophones::sample(const Model& m, std::vector<double>& out) const {
  const double* vx = m.nodes.vx.data();
  const double* vy = m.nodes.vy.data();
  for (std::size_t i = 0; i < receivers_.size(); ++i) {
    const Receiver& r = receivers_[i];
    double sx = -0.0, sy = -0.0;  // another rank's receiver: -0, which adds nothing, not even a sign
    if (r.triangle != kNone) {
      sx = sy = 0.0;
      for (int k = 0; k < 3; ++k) {
        sx += r.weights[k] * vx[r.nodes[k]];
        sy += r.weights[k] * vy[r.nodes[k]];
      }
    }
    out[2 * i] = sx;
    out[2 * i + 1] = sy;
  }
  if (comm_ && !out.empty()) comm_->sum(out.data(), static_cast<int>(out.size()));
}

void Geophones::afterStep(Model& m, RunContext&) {
  // Velocities live at the half step; an acceleration from two of them at the whole step before.
  sample(m, now_);
  double t = m.time - 0.5 * m.dt;
  if (acceleration_) {
    for (std::size_t k = 0; k < now_.size(); ++k) {
      const double v = now_[k];
      now_[k] = (v - velocity_last_[k]) / m.dt;
      velocity_last_[k] = v;
    }
    t = m.time - m.dt;
  }
  // Every sample time in (t_last, t], linear in time between the two values.
  TimeSeries& s = m.series[series_];
  const std::size_t width = 1 + now_.size();
  for (double ts = static_cast<double>(next_sample_) * every_; ts <= t;
       ts = static_cast<double>(++next_sample_) * every_) {
    const double f = t > t_last_ ? (ts - t_last_) / (t - t_last_) : 1.0;
    // One row at a time, written in place: one size check a sample, not one a value.
    const std::size_t at = s.rows.size();
    s.rows.resize(at + width);
    double* __restrict row = s.rows.data() + at;
    row[0] = ts;
    for (std::size_t k = 0; k < now_.size(); ++k) row[1 + k] = last_[k] + f * (now_[k] - last_[k]);
  }
  std::swap(last_, now_);
  t_last_ = t;
}

void Geophones::finish(Model& m, RunContext& ctx, nlohmann::json& summary) {
  const TimeSeries& s = m.series[series_];
  const std::size_t width = 1 + 2 * receivers_.size();
  const std::size_t samples = s.rows.size() / width;
  nlohmann::json d = {{"receivers", receivers_.size()},
                      {"samples", samples},
                      {"sample_rate_Hz", 1.0 / every_},
                      {"quantity", acceleration_ ? "acceleration" : "velocity"},
                      {"series", "/series/geophones"}};
  if (!ctx.out_dir.empty() && samples > 0) {
    const auto dir = std::filesystem::path(ctx.out_dir) / "geophones";
    std::filesystem::create_directories(dir);
    Trace tr;
    tr.network = p_.string("network");
    tr.location = p_.string("location");
    tr.sample_rate = 1.0 / every_;
    tr.start_time =
        static_cast<double>(ms_timestr2hptime(const_cast<char*>(p_.string("start_time").c_str()))) / HPTMODULUS;
    const char instrument = acceleration_ ? 'N' : 'H';
    for (std::size_t i = 0; i < receivers_.size(); ++i)
      for (int c = 0; c < 2; ++c) {
        tr.station = receivers_[i].station;
        tr.channel = {bandCode(tr.sample_rate), instrument, c == 0 ? '1' : '2'};  // 1: x, 2: y
        tr.samples.resize(samples);
        for (std::size_t j = 0; j < samples; ++j) tr.samples[j] = s.rows[j * width + 1 + 2 * i + c];
        writeMiniSeed(
            (dir / (tr.network + "." + tr.station + "." + tr.location + "." + tr.channel + ".mseed")).string(), tr);
      }
    d["miniseed"] = "geophones/";
  }
  summary["geophones"] = d;
}

template <class Self, class Visit>
void Geophones::stateFields(Self& self, Visit&& visit) {
  visit("last", self.last_, static_cast<long>(self.last_.size()));
  visit("velocity_last", self.velocity_last_, static_cast<long>(self.velocity_last_.size()));
  visit("t_last", self.t_last_);
  visit("next_sample", self.next_sample_);
}

void Geophones::saveState(StateWriter& w) const { stateFields(*this, SaveFields{w}); }
void Geophones::loadState(StateReader& r) { stateFields(*this, LoadFields{r}); }

}  // namespace crackle::geophones
