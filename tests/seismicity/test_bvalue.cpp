// b-value: closed form on a hand-made catalogue, and synthetic Gutenberg-Richter catalogues.
#include <doctest/doctest.h>

#include <cmath>
#include <numbers>
#include <vector>

#include "crackle/error.hpp"
#include "crackle/post.hpp"
#include "synthetic.hpp"

using namespace crackle;

namespace {
// N = 1e4 magnitudes with b = `b` above Mc = 1.0, continuous from Mc - dM/2, binned at 0.1.
std::vector<double> gutenbergRichter(double b, std::uint64_t seed) {
  test::Sampler s(seed);
  std::vector<double> m;
  for (int i = 0; i < 10000; ++i) m.push_back(roundToBin(0.95 + s.exponential(b * std::numbers::ln10), 0.1));
  return m;
}
}  // namespace

TEST_CASE("b-value equals the closed form on a hand-made catalogue (1e-12)") {
  const std::vector<double> m = {0.8, 0.9, 1.0, 1.0, 1.0, 1.1, 1.2, 1.3, 1.5, 1.0, 1.1};
  // MAXC: bin 1.0 holds 4 events. Above it: 1.0 x4, 1.1 x2, 1.2, 1.3, 1.5 (n = 9).
  const double mean = (4 * 1.0 + 2 * 1.1 + 1.2 + 1.3 + 1.5) / 9.0;
  double ss = 0;
  for (double v : {1.0, 1.0, 1.0, 1.0, 1.1, 1.1, 1.2, 1.3, 1.5}) ss += (v - mean) * (v - mean);
  const double b = std::numbers::log10e / (mean - (1.0 - 0.05));
  BValueOptions o;
  o.min_events = 2;
  const BValueResult r = bValue(m, o);
  CHECK(r.mc == doctest::Approx(1.0).epsilon(1e-12));
  CHECK(r.n == 9);
  CHECK(r.b == doctest::Approx(b).epsilon(1e-12));
  CHECK(r.sigma_b == doctest::Approx(2.30 * b * b * std::sqrt(ss / (9.0 * 8.0))).epsilon(1e-12));
  CHECK(r.sigma_b_aki == doctest::Approx(b / 3.0).epsilon(1e-12));
  CHECK(r.a == doctest::Approx(std::log10(9.0) + b * 1.0).epsilon(1e-12));
  o.method = "tinti_mulargia";
  const double beta = std::log(1.0 + 0.1 / (mean - 1.0)) / 0.1;
  CHECK(bValue(m, o).b == doctest::Approx(beta / std::numbers::ln10).epsilon(1e-12));
  o.mc_method = "fixed";
  o.mc_fixed = 1.1;
  o.method = "utsu";
  const double mean11 = (2 * 1.1 + 1.2 + 1.3 + 1.5) / 5.0;
  CHECK(bValue(m, o).b == doctest::Approx(std::numbers::log10e / (mean11 - 1.05)).epsilon(1e-12));
  o.mc_method = "maxc";
  o.mc_correction = 0.2;
  CHECK(bValue(m, o).mc == doctest::Approx(1.2).epsilon(1e-12));
}

// Utsu's bin correction is biased low by about one Shi-Bolt sigma at b = 1.6 with dM = 0.1
// (b dM ln10 = 0.37; exact: b = 1.582); Tinti-Mulargia is unbiased. One fixed seed for all.
TEST_CASE("b-value of synthetic GR catalogues within 3 Shi-Bolt sigmas (b = 0.6, 1.0, 1.6)") {
  for (const std::string method : {"utsu", "tinti_mulargia"}) {
    for (const std::string mc : {"maxc", "gft", "mbs"}) {
      for (double b : {0.6, 1.0, 1.6}) {
        BValueOptions o;
        o.method = method;
        o.mc_method = mc;
        const BValueResult r = bValue(gutenbergRichter(b, 2026), o);
        CAPTURE(method);
        CAPTURE(mc);
        CAPTURE(b);
        CAPTURE(r.b);
        CAPTURE(r.mc);
        CHECK(r.mc == doctest::Approx(1.0).epsilon(1e-9));
        CHECK(std::abs(r.b - b) <= 3.0 * r.sigma_b);
        CHECK(r.sigma_b == doctest::Approx(b / 100.0).epsilon(0.15));  // ~ b / sqrt(N)
      }
    }
  }
}

TEST_CASE("b-value refuses too few events above Mc") {
  CHECK_THROWS_AS(bValue(std::vector<double>{1.0, 1.1, 1.2}, BValueOptions{}), InputError);
}

TEST_CASE("b-value of magnitudes with no spread above Mc is not estimable, not 2 log10(e) / dM") {
  // All equal: Aki-Utsu would give log10(e) / (dM / 2) = 8.69 at dM 0.1 with sigma 0.
  const std::vector<double> same(50, -1.3);
  for (const char* mc : {"maxc", "gft", "mbs"}) {
    BValueOptions o;
    o.mc_method = mc;
    try {
      bValue(same, o);
      FAIL("b-value of 50 equal magnitudes with mc " << mc);
    } catch (const InputError& e) {
      CHECK(std::string(e.what()) ==
            "b-value: all 50 events at or above Mc = -1.3 lie in one bin of width 0.1: with no magnitude spread b "
            "is not estimable");
    }
  }
  // Tinti-Mulargia would give log(1 + dM / 0) = infinity.
  BValueOptions tm;
  tm.method = "tinti_mulargia";
  CHECK_THROWS_WITH_AS(bValue(same, tm), doctest::Contains("no magnitude spread"), InputError);
  // Spread inside one bin is none once binned: -1.31 and -1.29 round to -1.3.
  std::vector<double> one_bin(25, -1.31);
  one_bin.insert(one_bin.end(), 25, -1.29);
  CHECK_THROWS_WITH_AS(bValue(one_bin, BValueOptions{}), doctest::Contains("no magnitude spread"), InputError);
  // One event in the next bin is spread: b = log10(e) / (mean - (Mc - dM/2)), mean = Mc + 0.1 / 51.
  std::vector<double> spread(50, -1.3);
  spread.push_back(-1.2);
  const double mean = -1.3 + 0.1 / 51.0;
  CHECK(bValue(spread, BValueOptions{}).b == doctest::Approx(std::numbers::log10e / (mean + 1.35)).epsilon(1e-12));
}

TEST_CASE("b-value refuses more than kMaxBins magnitude bins before binning") {
  // One magnitude at 1e6 (or a bin of 1e-9) would make 1e7 bins: refused, not allocated.
  std::vector<double> m(20, 0.5);
  m.push_back(1e6);
  CHECK_THROWS_WITH_AS(bValue(m, BValueOptions{}),
                       "b-value: magnitudes from 0.5 to 1e+06 at bin 0.1 make more than 10000 bins: widen the bin",
                       InputError);
  std::vector<double> fine{-1.0, 1.0};
  BValueOptions o;
  o.bin = 1e-9;
  CHECK_THROWS_WITH_AS(bValue(fine, o), doctest::Contains("more than 10000 bins"), InputError);
  // The range [kMagnitudeMin, kMagnitudeMax] at the default bin is within the bound.
  CHECK((kMagnitudeMax - kMagnitudeMin) / BValueOptions{}.bin + 1 <= static_cast<double>(kMaxBins));
}

TEST_CASE("b-value with a fixed Mc far outside the magnitudes has no events above it, without overflow") {
  std::vector<double> m(30, 0.5);
  m.push_back(0.7);
  BValueOptions o;
  o.mc_method = "fixed";
  o.mc_fixed = 1e300;
  CHECK_THROWS_WITH_AS(bValue(m, o), doctest::Contains("b-value: 0 events at or above Mc = 0.8"), InputError);
  o.mc_fixed = -1e300;  // every event is above: the fit over all 31
  CHECK(bValue(m, o).n == 31);
}
