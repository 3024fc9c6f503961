// The geophones monitor: its miniSEED files read back through libmseed's own reader, and the
// P wave of a point-like source in a plate at receivers r: arrival at r / c_p, amplitude ~ r^-1/2
// over r = 0.2 ... 0.8 m.
#include <doctest/doctest.h>
#include <libmseed.h>

#include <cmath>
#include <filesystem>
#include <nlohmann/json.hpp>

#include "crackle/process.hpp"
#include "crackle_test.hpp"
#include "miniseed.hpp"

using namespace crackle;

namespace {
std::string freshDir(const std::string& name) {
  const auto dir = std::filesystem::path(CRACKLE_BINARY_DIR) / "tests" / "geophones_tmp" / name;
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir.string();
}

// An explosive point-like source at the corner of a quarter plate: a radial force on the nodes
// within `radius`, of total magnitude `peak` sin^2(pi t / T) for t < T.
class RadialSource final : public Load {
 public:
  RadialSource(double radius, double peak, double duration) : radius_(radius), peak_(peak), duration_(duration) {}
  void addForces(Model& m) override {
    const double t = m.time;
    if (t >= duration_) return;
    const double s = std::sin(M_PI * t / duration_), f = peak_ * s * s;
    for (Index i = 0; i < m.nodes.size(); ++i) {
      const double x = m.nodes.X[i], y = m.nodes.Y[i], r = std::hypot(x, y);
      if (r > 0.0 && r <= radius_) {
        m.nodes.fx[i] += f * x / r;
        m.nodes.fy[i] += f * y / r;
      }
    }
  }

 private:
  double radius_, peak_, duration_;
};

// Symmetry planes x = 0 and y = 0 of a quarter plate: no normal velocity there.
class Rollers final : public Load {
 public:
  void constrain(Model& m) override {
    for (Index i = 0; i < m.nodes.size(); ++i) {
      if (m.nodes.X[i] < 1e-9) m.nodes.vx[i] = 0.0;
      if (m.nodes.Y[i] < 1e-9) m.nodes.vy[i] = 0.0;
    }
  }
};
}  // namespace

TEST_CASE("miniSEED written by crackle reads back through libmseed with the same samples, rate and start") {
  geophones::Trace t;
  t.network = "CK";
  t.station = "G001";
  t.location = "";
  t.channel = "JH1";
  t.sample_rate = 1e6;               // 1 us
  t.start_time = 1574512496.123456;  // 2019-11-23T12:34:56.123456 UTC
  for (int i = 0; i < 3000; ++i) t.samples.push_back(1e-3 * std::sin(0.01 * i) * std::exp(-1e-3 * i) + 1e-9 * i);
  const std::string path = freshDir("roundtrip") + "/CK.G001..JH1.mseed";
  geophones::writeMiniSeed(path, t);

  MSTraceGroup* group = nullptr;
  REQUIRE(ms_readtraces(&group, const_cast<char*>(path.c_str()), 0, -1.0, -1.0, 0, 1, 1, 0) == MS_NOERROR);
  REQUIRE(group->numtraces == 1);
  const MSTrace* tr = group->traces;
  CHECK(std::string(tr->network) == "CK");
  CHECK(std::string(tr->station) == "G001");
  CHECK(std::string(tr->channel) == "JH1");
  CHECK(tr->samprate == 1e6);
  CHECK(tr->starttime == static_cast<hptime_t>(1574512496123456LL));
  char when[64];
  ms_hptime2isotimestr(tr->starttime, when, 1);
  CHECK(std::string(when) == "2019-11-23T12:34:56.123456");
  REQUIRE(tr->numsamples == 3000);
  REQUIRE(tr->sampletype == 'd');
  const double* s = static_cast<const double*>(tr->datasamples);
  long differ = 0;
  for (int i = 0; i < 3000; ++i) differ += s[i] != t.samples[i];
  CHECK(differ == 0);  // float64: bit for bit
  mst_freegroup(&group);
}

TEST_CASE("a point source in a plate: P arrives at r / c_p within one sample, RMS amplitude ~ r^-1/2 within 10 %") {
  // Quarter plate [0, 1]^2 m with symmetry planes; a radial force pulse of T = 16 us (c_p T = 58 mm,
  // ten elements) on the nodes within 8 mm of the corner (the source); receivers at r = 0.2 ... 0.8 m
  // on the 30 degree ray, sampled every 2 us. The nearest reflection (off x = 1) reaches r = 0.8 m
  // after 0.57 m more travel than the direct wave: the run ends before it.
  const MeshData mesh = test::meshOf("{domain: {rectangle: {min: [0, 0], max: [1, 1]}}, mesh: {size: 0.006}}");
  const double every = 2e-6;
  const double c30 = std::cos(M_PI / 6), s30 = std::sin(M_PI / 6);
  char yaml[512];
  std::snprintf(yaml, sizeof yaml, "{line: {from: [%.17g, %.17g], to: [%.17g, %.17g], count: 4}, every: 2 us}",
                0.2 * c30, 0.2 * s30, 0.8 * c30, 0.8 * s30);
  auto geo = test::make<Monitor>("geophones", yaml);
  auto sim = test::makeSimulation(
      mesh, test::kRock, {std::make_shared<RadialSource>(0.0065, 1e3, 24e-6), std::make_shared<Rollers>(), geo}, 0.5);
  Model& m = sim->model();
  const double cp = std::sqrt(36e9 / 2700.0);
  RunContext ctx;
  const double end = 0.8 / cp + 40e-6;
  while (m.time < end) sim->step(ctx);
  nlohmann::json summary;
  geo->finish(m, ctx, summary);
  const TimeSeries* series = nullptr;
  for (const TimeSeries& s : m.series)
    if (s.name == "geophones") series = &s;
  REQUIRE(series != nullptr);
  REQUIRE(series->columns.size() == 9);
  const std::size_t width = 9, rows = series->rows.size() / width;
  CHECK(rows == static_cast<std::size_t>(std::floor((m.time - 0.5 * m.dt) / every)) + 1);
  double amplitude_sqrt_r[4];
  for (int k = 0; k < 4; ++k) {
    const double r = 0.2 * (k + 1);
    std::vector<double> vr(rows);
    double peak = 0.0;
    for (std::size_t j = 0; j < rows; ++j) {
      const double* row = &series->rows[j * width];
      vr[j] = row[1 + 2 * k] * c30 + row[2 + 2 * k] * s30;
      peak = std::max(peak, std::abs(vr[j]));
    }
    // The arrival: the first sample at 10 % of the peak. Below that the front's foot runs ahead
    // (numerical dispersion spreads it: the 1 % level travels at 1.03 c_p here, the 10 % level at c_p).
    std::size_t first = 0;
    while (first < rows && std::abs(vr[first]) < 0.1 * peak) ++first;
    REQUIRE(first < rows);
    const double t_arrival = series->rows[first * width];
    // The amplitude: RMS over 150 us from the arrival. In 2-D the energy flux r <v^2> is conserved,
    // whatever dispersion does to the pulse's shape; the peak itself is still growing towards its
    // far-field r^-1/2 at r = 2 c_p T (0.21 to 0.26 times sqrt(r) from 0.2 to 0.8 m).
    double sum = 0.0;
    for (std::size_t j = first; j < rows && j < first + 75; ++j) sum += vr[j] * vr[j];
    const double rms = std::sqrt(sum / 75.0);
    MESSAGE("r = " << r << " m: arrival " << t_arrival * 1e6 << " us, r / c_p = " << r / cp * 1e6 << " us; rms sqrt(r) "
                   << rms * std::sqrt(r) << ", peak sqrt(r) " << peak * std::sqrt(r));
    CHECK(std::abs(t_arrival - r / cp) <= every);
    amplitude_sqrt_r[k] = rms * std::sqrt(r);
  }
  CHECK(std::abs(amplitude_sqrt_r[3] / amplitude_sqrt_r[0] - 1.0) <= 0.10);
  CHECK(std::abs(amplitude_sqrt_r[1] / amplitude_sqrt_r[0] - 1.0) <= 0.10);
  CHECK(std::abs(amplitude_sqrt_r[2] / amplitude_sqrt_r[0] - 1.0) <= 0.10);
  CHECK(summary["geophones"]["receivers"] == 4);
}

TEST_CASE("geophones interpolate in the triangle and in time: a linear field is recorded exactly") {
  // One triangle (0,0), (1,0), (0,1); velocity v = (a t + b X, c t + d Y) at the half steps. A
  // receiver at (0.2, 0.3) records it exactly (linear in space), on the uniform grid of `every`
  // (linear in time), and its acceleration is (a, c).
  const double a = 3.0, b = 0.5, c = -2.0, d = 0.25;
  for (const char* quantity : {"velocity", "acceleration"}) {
    Model m;
    m.nodes.resize(3);
    m.nodes.X = {0, 1, 0};
    m.nodes.Y = {0, 0, 1};
    m.triangles.resize(1);
    m.triangles.nodes[0] = {0, 1, 2};
    auto geo = test::make<Monitor>(
        "geophones", std::string("{receivers: [{at: [0.2, 0.3]}], every: 0.7 us, quantity: ") + quantity + "}");
    RunContext ctx;
    REQUIRE(geo->setup(m, ctx));
    m.dt = 0.3e-6;
    for (long n = 1; n <= 40; ++n) {
      m.time = static_cast<double>(n) * m.dt;
      m.step = n;
      const double th = m.time - 0.5 * m.dt;
      for (Index i = 0; i < 3; ++i) {
        m.nodes.vx[i] = a * th + b * m.nodes.X[i];
        m.nodes.vy[i] = c * th + d * m.nodes.Y[i];
      }
      geo->afterStep(m, ctx);
    }
    const TimeSeries& s = m.series[0];
    REQUIRE(s.columns == std::vector<std::string>{"time_s", "G001_x", "G001_y"});
    const std::size_t rows = s.rows.size() / 3;
    // Samples k 0.7 us up to 11.85 us (velocity, at 40 dt - dt/2) or 11.7 us (acceleration, 39 dt).
    CHECK(rows == 17u);
    for (std::size_t j = 0; j < rows; ++j) {
      const double t = s.rows[3 * j];
      CHECK(t == doctest::Approx(static_cast<double>(j) * 0.7e-6).epsilon(1e-12));
      if (std::string(quantity) == "velocity") {
        if (t < 0.5 * m.dt) continue;  // before the first half step: the state at set-up (rest)
        CHECK(s.rows[3 * j + 1] == doctest::Approx(a * t + b * 0.2).epsilon(1e-12));
        CHECK(s.rows[3 * j + 2] == doctest::Approx(c * t + d * 0.3).epsilon(1e-12));
      } else {
        if (t < 2.0 * m.dt) continue;  // the first difference starts from the state at set-up
        // A difference of velocities of 0.1 m/s that differ by 1e-6 m/s: 1e-16 / 1e-5 rounding.
        CHECK(s.rows[3 * j + 1] == doctest::Approx(a).epsilon(1e-8));
        CHECK(s.rows[3 * j + 2] == doctest::Approx(c).epsilon(1e-8));
      }
    }
  }
}
