#include "waveform_location.hpp"

#include <H5Cpp.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <sstream>

#include "picking.hpp"

namespace crackle::geophones {

namespace {
struct Series {
  std::vector<std::string> columns;
  std::vector<double> rows;
  std::size_t width = 0, count = 0;
};

Series readSeries(H5::H5File& f, const std::string& name, const std::string& path) {
  if (!f.nameExists("/series") || !f.openGroup("/series").nameExists(name))
    throw InputError(Place{path}, "no /series/" + name + ": the run had no geophones monitor");
  H5::DataSet ds = f.openDataSet("/series/" + name);
  hsize_t dims[2] = {0, 0};
  ds.getSpace().getSimpleExtentDims(dims);
  Series s;
  s.count = dims[0];
  s.width = dims[1];
  s.rows.resize(dims[0] * dims[1]);
  if (!s.rows.empty()) ds.read(s.rows.data(), H5::PredType::NATIVE_DOUBLE);
  return s;
}

double median(std::vector<double> v) {
  if (v.empty()) return std::numeric_limits<double>::quiet_NaN();
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}
}  // namespace

std::string WaveformLocation::doc() {
  return "Detects events on the run's geophone traces (results.h5 /series/geophones) by STA/LTA on v_x^2 + v_y^2, "
         "associates picks across receivers, locates each by grid search with the P-wave speed of the rock at the "
         "receivers, and matches the located events one to one with the model's catalogue (nearest in time within "
         "match_time, then in place): time and place errors, and the detected fraction against magnitude, the "
         "field's detectability curve. Writes located_events.csv.";
}

ParamSpec WaveformLocation::validParams() {
  ParamSpec s(doc());
  const StaLtaOptions d;
  s.real("sta", d.sta, "s", "short-term window").above(0.0);
  s.real("lta", d.lta, "s", "long-term window").above(0.0);
  s.real("on", d.on, "", "STA/LTA ratio that triggers a pick").above(1.0);
  s.real("off", d.off, "", "ratio below which a triggered trace re-arms").above(0.0);
  s.real("water_level", d.floor, "", "least LTA, relative to the trace's largest energy (noise-free traces)")
      .above(0.0);
  s.integer("min_stations", 3, "receivers that must pick an event for it to be located").atLeast(3);
  s.real("grid", 0.01, "m", "grid-search spacing (refined once to a tenth around the best node)").above(0.0);
  s.realList("region", {}, "m",
             "search box [x_min, y_min, x_max, y_max]; default the receivers' and the catalogue's "
             "bounding box");
  s.realOptional("p_wave_speed", "m/s", "default: the mean of the rock's at the receivers (recorded by the monitor)")
      .above(0.0);
  s.realOptional("match_time", "s",
                 "largest origin-time error of a match; default the largest travel time across the array")
      .above(0.0);
  s.real("magnitude_bin", 0.5, "", "bin width of the detected fraction against magnitude").above(0.0);
  s.string("file", "located_events.csv", "output file in the output folder");
  return s;
}

WaveformLocation::WaveformLocation(const Params& p) : p_(p) {
  if (!p.realList("region").empty() && p.realList("region").size() != 4)
    throw InputError(p.place("region"), "region must be [x_min, y_min, x_max, y_max]");
  if (!(p.real("lta") > p.real("sta"))) throw InputError(p.place("lta"), "lta must be longer than sta");
}

namespace {

// The traces of results.h5 /series/geophones and where the receivers are; c the P-wave speed
// recorded with them (their mean), unless the entry gives one.
struct Recording {
  Series traces;
  std::vector<double> rx, ry;
  double c = 0.0;
};
Recording readRecording(const PostContext& ctx, const Params& p) {
  const PostState& st = ctx.state;
  if (st.run_dir.empty()) throw InputError(ctx.place, "waveform_location needs a run folder with geophone traces");
  const std::string path = (std::filesystem::path(st.run_dir) / "results.h5").string();
  if (!std::filesystem::exists(path)) throw InputError(Place{path}, "no results.h5 in the run folder");
  Recording r;
  Series where;
  try {
    H5::Exception::dontPrint();
    H5::H5File f(path, H5F_ACC_RDONLY);
    r.traces = readSeries(f, "geophones", path);
    where = readSeries(f, "geophone_receivers", path);
  } catch (const H5::Exception& e) {
    throw InputError(Place{path}, "cannot read the geophone series: " + e.getDetailMsg());
  }
  const std::size_t nr = where.count;
  if (r.traces.width != 1 + 2 * nr || r.traces.count < 2)
    throw InputError(Place{path}, "/series/geophones does not match its receivers");
  r.rx.resize(nr);
  r.ry.resize(nr);
  for (std::size_t i = 0; i < nr; ++i) {
    r.rx[i] = where.rows[3 * i];
    r.ry[i] = where.rows[3 * i + 1];
    r.c += where.rows[3 * i + 2] / static_cast<double>(nr);
  }
  if (p.has("p_wave_speed")) r.c = p.real("p_wave_speed");
  if (!(r.c > 0.0)) throw InputError(ctx.place, "no P-wave speed recorded: give p_wave_speed");
  return r;
}

// STA/LTA picks on each receiver's energy, receiver by receiver.
std::vector<Pick> pickAll(const Recording& r, const Params& p) {
  StaLtaOptions o;
  o.sta = p.real("sta");
  o.lta = p.real("lta");
  o.on = p.real("on");
  o.off = p.real("off");
  o.floor = p.real("water_level");
  const Series& tr = r.traces;
  const double t0 = tr.rows[0], dt = tr.rows[tr.width] - tr.rows[0];
  std::vector<Pick> picks;
  std::vector<double> energy(tr.count);
  for (std::size_t i = 0; i < r.rx.size(); ++i) {
    for (std::size_t j = 0; j < tr.count; ++j) {
      const double* row = &tr.rows[j * tr.width];
      energy[j] = row[1 + 2 * i] * row[1 + 2 * i] + row[2 + 2 * i] * row[2 + 2 * i];
    }
    for (double t : staLtaPicks(energy, t0, dt, o)) picks.push_back({i, t});
  }
  return picks;
}

// The search box: the entry's `region`, or the receivers' and the events' bounding box.
std::array<double, 4> searchBox(const Recording& r, const Catalog& events, const std::vector<double>& region) {
  std::array<double, 4> box{};
  if (region.size() == 4) {
    std::copy(region.begin(), region.end(), box.begin());
    return box;
  }
  box[0] = *std::min_element(r.rx.begin(), r.rx.end());
  box[1] = *std::min_element(r.ry.begin(), r.ry.end());
  box[2] = *std::max_element(r.rx.begin(), r.rx.end());
  box[3] = *std::max_element(r.ry.begin(), r.ry.end());
  for (std::size_t k = 0; k < events.size(); ++k) {
    box[0] = std::min(box[0], events.x[k]);
    box[1] = std::min(box[1], events.y[k]);
    box[2] = std::max(box[2], events.x[k]);
    box[3] = std::max(box[3], events.y[k]);
  }
  return box;
}

// One-to-one matching with the model's events: each located event, in time order, takes the
// unmatched model event nearest in place among those within match_time of its origin time.
struct Matching {
  std::vector<long> match;  // per located event: the model event, or -1
  std::vector<char> taken;  // per model event
  std::vector<double> time_errors, place_errors;
};
Matching matchEvents(const std::vector<Location>& located, const Catalog& cat, double match_time) {
  Matching mt{std::vector<long>(located.size(), -1), std::vector<char>(cat.size(), 0), {}, {}};
  for (std::size_t l = 0; l < located.size(); ++l) {
    double best = std::numeric_limits<double>::infinity();
    for (std::size_t k = 0; k < cat.size(); ++k) {
      if (mt.taken[k] || std::abs(cat.time[k] - located[l].time) > match_time) continue;
      const double d = std::hypot(cat.x[k] - located[l].x, cat.y[k] - located[l].y);
      if (d < best) {
        best = d;
        mt.match[l] = static_cast<long>(k);
      }
    }
    if (mt.match[l] >= 0) {
      mt.taken[static_cast<std::size_t>(mt.match[l])] = 1;
      mt.time_errors.push_back(located[l].time - cat.time[static_cast<std::size_t>(mt.match[l])]);
      mt.place_errors.push_back(best);
    }
  }
  return mt;
}

void writeLocated(const std::string& path, const std::vector<Location>& located, const Matching& mt,
                  const Catalog& cat) {
  std::ofstream out(path);
  out.precision(17);
  out << "id,time_s,x_m,y_m,rms_s,stations,model_id,time_error_s,place_error_m\n";
  for (std::size_t l = 0; l < located.size(); ++l) {
    const Location& L = located[l];
    out << l + 1 << ',' << L.time << ',' << L.x << ',' << L.y << ',' << L.rms << ',' << L.picks.size() << ',';
    if (mt.match[l] >= 0) {
      const std::size_t k = static_cast<std::size_t>(mt.match[l]);
      out << cat.id[k] << ',' << L.time - cat.time[k] << ',' << std::hypot(cat.x[k] - L.x, cat.y[k] - L.y);
    } else {
      out << ",,";
    }
    out << '\n';
  }
}

// Detected fraction against magnitude (the population's magnitude: energy or moment).
nlohmann::json detectability(const Catalog& cat, const std::vector<char>& taken, double bin) {
  nlohmann::json curve = nlohmann::json::array();
  double m_lo = std::numeric_limits<double>::infinity(), m_hi = -m_lo;
  for (double m : cat.magnitude)
    if (std::isfinite(m)) {
      m_lo = std::min(m_lo, m);
      m_hi = std::max(m_hi, m);
    }
  if (!std::isfinite(m_lo)) return curve;
  for (double lo = std::floor(m_lo / bin) * bin; lo <= m_hi; lo += bin) {
    long n = 0, found = 0;
    for (std::size_t k = 0; k < cat.size(); ++k)
      if (cat.magnitude[k] >= lo && cat.magnitude[k] < lo + bin) {
        ++n;
        found += taken[k];
      }
    if (n > 0)
      curve.push_back({{"magnitude_min", lo},
                       {"magnitude_max", lo + bin},
                       {"events", n},
                       {"detected", found},
                       {"fraction", static_cast<double>(found) / static_cast<double>(n)}});
  }
  return curve;
}

double absMax(const std::vector<double>& v) {
  double m = 0.0;
  for (double x : v) m = std::max(m, std::abs(x));
  return v.empty() ? std::numeric_limits<double>::quiet_NaN() : m;
}

}  // namespace

nlohmann::json WaveformLocation::run(PostContext& ctx) {
  const Recording rec = readRecording(ctx, p_);
  const std::vector<Pick> picks = pickAll(rec, p_);
  const std::array<double, 4> box = searchBox(rec, ctx.events, p_.realList("region"));
  // Picks within the array's aperture over c (and two samples) of each other are one event.
  double aperture = 0.0;
  for (std::size_t i = 0; i < rec.rx.size(); ++i)
    for (std::size_t j = i + 1; j < rec.rx.size(); ++j)
      aperture = std::max(aperture, std::hypot(rec.rx[i] - rec.rx[j], rec.ry[i] - rec.ry[j]));
  const double dt = rec.traces.rows[rec.traces.width] - rec.traces.rows[0];
  const double span = aperture / rec.c + 2.0 * dt;
  const std::vector<Location> located =
      locate(picks, rec.rx, rec.ry, rec.c, span, static_cast<std::size_t>(p_.integer("min_stations")), box.data(),
             p_.real("grid"));
  const Catalog& cat = ctx.events;
  const Matching mt = matchEvents(located, cat, p_.has("match_time") ? p_.real("match_time") : span);
  writeLocated(ctx.outPath(p_.string("file")), located, mt, cat);
  std::vector<double> abs_time(mt.time_errors.size());
  std::transform(mt.time_errors.begin(), mt.time_errors.end(), abs_time.begin(), [](double x) { return std::abs(x); });
  const long matched = static_cast<long>(mt.time_errors.size());
  return {{"picks", picks.size()},
          {"located", located.size()},
          {"matched", matched},
          {"model_events", cat.size()},
          {"detected_fraction", cat.empty() ? 0.0 : static_cast<double>(matched) / static_cast<double>(cat.size())},
          {"p_wave_speed_m_s", rec.c},
          {"time_error_s", {{"median_abs", median(abs_time)}, {"max_abs", absMax(mt.time_errors)}}},
          {"place_error_m", {{"median", median(mt.place_errors)}, {"max", absMax(mt.place_errors)}}},
          {"detectability", detectability(cat, mt.taken, p_.real("magnitude_bin"))},
          {"file", p_.string("file")}};
}

}  // namespace crackle::geophones
