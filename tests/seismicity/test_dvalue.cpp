// Correlation dimension on point sets with known dimension (physics.md section 15).
#include <doctest/doctest.h>

#include <cmath>
#include <string>
#include <vector>

#include "crackle/error.hpp"
#include "crackle/post.hpp"
#include "synthetic.hpp"

using namespace crackle;

namespace {
struct Cloud {
  std::vector<double> x, y, z;
};

DValueResult autoD(const Cloud& c) { return dValue(correlationIntegral(c.x, c.y, c.z), DValueOptions{}); }
}  // namespace

TEST_CASE("D-value: random points on a line give 1 within 0.05 (2-D and 3-D)") {
  test::Sampler s(3);
  Cloud c2, c3;
  for (int i = 0; i < 3000; ++i) {
    const double u = s.uniform();
    c2.x.push_back(1.0 + 30.0 * u);
    c2.y.push_back(-2.0 + 40.0 * u);
    c3.x.push_back(5.0 * u);
    c3.y.push_back(-2.0 * u);
    c3.z.push_back(100.0 + 7.0 * u);
  }
  const DValueResult d2 = autoD(c2), d3 = autoD(c3);
  CAPTURE(d2.r_min);
  CAPTURE(d2.r_max);
  CHECK(d2.D == doctest::Approx(1.0).epsilon(0.05));
  CHECK(d3.D == doctest::Approx(1.0).epsilon(0.05));
  CHECK(d3.ci.dimensions == 3);
  CHECK(d2.r2 > 0.99);
  CHECK(d2.r_min < d2.r_max);
  CHECK(d2.n_pairs == 3000L * 2999L / 2);
}

TEST_CASE("D-value: a Sierpinski triangle gives log 3 / log 2 within 0.05") {
  test::Sampler s(5);
  const double vx[3] = {0.0, 1.0, 0.5}, vy[3] = {0.0, 0.0, std::sqrt(3.0) / 2.0};
  Cloud c;
  double px = 0.3, py = 0.2;
  for (int i = 0; i < 6020; ++i) {
    const int k = static_cast<int>(3.0 * s.uniform());
    px = 0.5 * (px + vx[k]);
    py = 0.5 * (py + vy[k]);
    if (i >= 20) {  // past the transient towards the attractor
      c.x.push_back(px);
      c.y.push_back(py);
    }
  }
  const DValueResult d = autoD(c);
  CAPTURE(d.r_min);
  CAPTURE(d.r_max);
  CHECK(d.D == doctest::Approx(std::log(3.0) / std::log(2.0)).epsilon(0.05 / 1.585));
}

TEST_CASE("D-value: uniform points in a square give 2 within 0.1") {
  test::Sampler s(9);
  Cloud c;
  for (int i = 0; i < 3000; ++i) {
    c.x.push_back(10.0 * s.uniform());
    c.y.push_back(10.0 * s.uniform());
  }
  const CorrelationIntegral ci = correlationIntegral(c.x, c.y, c.z);
  const DValueResult automatic = dValue(ci, DValueOptions{});
  CAPTURE(automatic.r_min);
  CAPTURE(automatic.r_max);
  CHECK(automatic.D == doctest::Approx(2.0).epsilon(0.05));
  DValueOptions interior;  // well inside the square: edge effects stay small
  interior.r_min = 0.1;
  interior.r_max = 1.0;
  const DValueResult given = dValue(ci, interior);
  CHECK_FALSE(given.automatic);
  CHECK(given.D == doctest::Approx(2.0).epsilon(0.05));
  CHECK(given.r_min >= 0.1 * (1 - 1e-9));
  CHECK(given.r_max <= 1.0 * (1 + 1e-9));
}

TEST_CASE("D-value subsamples deterministically beyond max_points") {
  test::Sampler s(13);
  Cloud c;
  for (int i = 0; i < 900; ++i) {
    c.x.push_back(s.uniform());
    c.y.push_back(s.uniform());
  }
  const CorrelationIntegral a = correlationIntegral(c.x, c.y, c.z, 60, 500);
  const CorrelationIntegral b = correlationIntegral(c.x, c.y, c.z, 60, 500);
  CHECK(a.n_points == 500);
  CHECK(a.C == b.C);
  CHECK(a.C.back() == doctest::Approx(1.0).epsilon(1e-12));
}

TEST_CASE("D-value of too few events says the automatic range is empty, not an inverted range") {
  // 30 events on a line: 435 pairs, so 100 pairs (min_pairs) lie below a radius only where
  // C >= 100 / 435 > c_max = 0.1.
  Cloud c;
  for (int i = 0; i < 30; ++i) {
    c.x.push_back(0.01 * i * i);
    c.y.push_back(0.0);
  }
  std::string what;
  try {
    autoD(c);
  } catch (const InputError& e) {
    what = e.what();
  }
  CHECK(what.find("the automatic fit range is empty") != std::string::npos);
  CHECK(what.find("give r_min and r_max") != std::string::npos);
  // A range given by hand still fits.
  DValueOptions given;
  given.r_min = 0.05;
  given.r_max = 5.0;
  const DValueResult r = dValue(correlationIntegral(c.x, c.y, c.z), given);
  CHECK(r.n_fit >= 3);
}
