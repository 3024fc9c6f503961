#include "waveform_location.hpp"

#include <H5Cpp.h>

#include <algorithm>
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

nlohmann::json WaveformLocation::run(PostContext& ctx) {
  const PostState& st = ctx.state;
  if (st.run_dir.empty()) throw InputError(ctx.place, "waveform_location needs a run folder with geophone traces");
  const std::string path = (std::filesystem::path(st.run_dir) / "results.h5").string();
  if (!std::filesystem::exists(path)) throw InputError(Place{path}, "no results.h5 in the run folder");
  Series traces, where;
  try {
    H5::Exception::dontPrint();
    H5::H5File f(path, H5F_ACC_RDONLY);
    traces = readSeries(f, "geophones", path);
    where = readSeries(f, "geophone_receivers", path);
  } catch (const H5::Exception& e) {
    throw InputError(Place{path}, "cannot read the geophone series: " + e.getDetailMsg());
  }
  const std::size_t nr = where.count;
  if (traces.width != 1 + 2 * nr || traces.count < 2)
    throw InputError(Place{path}, "/series/geophones does not match its receivers");
  std::vector<double> rx(nr), ry(nr);
  double c = 0.0;
  for (std::size_t i = 0; i < nr; ++i) {
    rx[i] = where.rows[3 * i];
    ry[i] = where.rows[3 * i + 1];
    c += where.rows[3 * i + 2] / static_cast<double>(nr);
  }
  if (p_.has("p_wave_speed")) c = p_.real("p_wave_speed");
  if (!(c > 0.0)) throw InputError(ctx.place, "no P-wave speed recorded: give p_wave_speed");

  // Picks, receiver by receiver.
  StaLtaOptions o;
  o.sta = p_.real("sta");
  o.lta = p_.real("lta");
  o.on = p_.real("on");
  o.off = p_.real("off");
  o.floor = p_.real("water_level");
  const double t0 = traces.rows[0], dt = traces.rows[traces.width] - traces.rows[0];
  std::vector<Pick> picks;
  std::vector<double> energy(traces.count);
  for (std::size_t i = 0; i < nr; ++i) {
    for (std::size_t j = 0; j < traces.count; ++j) {
      const double* row = &traces.rows[j * traces.width];
      energy[j] = row[1 + 2 * i] * row[1 + 2 * i] + row[2 + 2 * i] * row[2 + 2 * i];
    }
    for (double t : staLtaPicks(energy, t0, dt, o)) picks.push_back({i, t});
  }

  // Search box and association span.
  double box[4];
  const auto& region = p_.realList("region");
  if (region.size() == 4) {
    std::copy(region.begin(), region.end(), box);
  } else {
    box[0] = *std::min_element(rx.begin(), rx.end());
    box[1] = *std::min_element(ry.begin(), ry.end());
    box[2] = *std::max_element(rx.begin(), rx.end());
    box[3] = *std::max_element(ry.begin(), ry.end());
    for (std::size_t k = 0; k < ctx.events.size(); ++k) {
      box[0] = std::min(box[0], ctx.events.x[k]);
      box[1] = std::min(box[1], ctx.events.y[k]);
      box[2] = std::max(box[2], ctx.events.x[k]);
      box[3] = std::max(box[3], ctx.events.y[k]);
    }
  }
  double aperture = 0.0;
  for (std::size_t i = 0; i < nr; ++i)
    for (std::size_t j = i + 1; j < nr; ++j) aperture = std::max(aperture, std::hypot(rx[i] - rx[j], ry[i] - ry[j]));
  const double span = aperture / c + 2.0 * dt;
  const std::vector<Location> located =
      locate(picks, rx, ry, c, span, static_cast<std::size_t>(p_.integer("min_stations")), box, p_.real("grid"));

  // One-to-one matching with the model's events: each located event, in time order, takes the
  // unmatched model event nearest in place among those within match_time of its origin time.
  const Catalog& cat = ctx.events;
  const double match_time = p_.has("match_time") ? p_.real("match_time") : span;
  std::vector<long> match(located.size(), -1);
  std::vector<char> taken(cat.size(), 0);
  std::vector<double> time_errors, place_errors;
  for (std::size_t l = 0; l < located.size(); ++l) {
    double best = std::numeric_limits<double>::infinity();
    for (std::size_t k = 0; k < cat.size(); ++k) {
      if (taken[k] || std::abs(cat.time[k] - located[l].time) > match_time) continue;
      const double d = std::hypot(cat.x[k] - located[l].x, cat.y[k] - located[l].y);
      if (d < best) {
        best = d;
        match[l] = static_cast<long>(k);
      }
    }
    if (match[l] >= 0) {
      taken[static_cast<std::size_t>(match[l])] = 1;
      time_errors.push_back(located[l].time - cat.time[static_cast<std::size_t>(match[l])]);
      place_errors.push_back(best);
    }
  }

  std::ofstream out(ctx.outPath(p_.string("file")));
  out.precision(17);
  out << "id,time_s,x_m,y_m,rms_s,stations,model_id,time_error_s,place_error_m\n";
  for (std::size_t l = 0; l < located.size(); ++l) {
    const Location& L = located[l];
    out << l + 1 << ',' << L.time << ',' << L.x << ',' << L.y << ',' << L.rms << ',' << L.picks.size() << ',';
    if (match[l] >= 0) {
      const std::size_t k = static_cast<std::size_t>(match[l]);
      out << cat.id[k] << ',' << L.time - cat.time[k] << ',' << std::hypot(cat.x[k] - L.x, cat.y[k] - L.y);
    } else {
      out << ",,";
    }
    out << '\n';
  }

  // Detected fraction against magnitude (the population's magnitude: energy or moment).
  const double bin = p_.real("magnitude_bin");
  nlohmann::json curve = nlohmann::json::array();
  double m_lo = std::numeric_limits<double>::infinity(), m_hi = -m_lo;
  for (double m : cat.magnitude)
    if (std::isfinite(m)) {
      m_lo = std::min(m_lo, m);
      m_hi = std::max(m_hi, m);
    }
  if (std::isfinite(m_lo))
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
  auto absMax = [](const std::vector<double>& v) {
    double m = 0.0;
    for (double x : v) m = std::max(m, std::abs(x));
    return v.empty() ? std::numeric_limits<double>::quiet_NaN() : m;
  };
  std::vector<double> abs_time(time_errors.size());
  std::transform(time_errors.begin(), time_errors.end(), abs_time.begin(), [](double x) { return std::abs(x); });
  const long matched = static_cast<long>(time_errors.size());
  return {{"picks", picks.size()},
          {"located", located.size()},
          {"matched", matched},
          {"model_events", cat.size()},
          {"detected_fraction", cat.empty() ? 0.0 : static_cast<double>(matched) / static_cast<double>(cat.size())},
          {"p_wave_speed_m_s", c},
          {"time_error_s", {{"median_abs", median(abs_time)}, {"max_abs", absMax(time_errors)}}},
          {"place_error_m", {{"median", median(place_errors)}, {"max", absMax(place_errors)}}},
          {"detectability", curve},
          {"file", p_.string("file")}};
}

}  // namespace crackle::geophones
