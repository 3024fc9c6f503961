// Each law's traction-separation and traction-slip curve, through the nodal forces of a crack
// element, against the formulas of physics.md at 50 points (1e-12 relative).
#include <doctest/doctest.h>

#include "crackle/crack_geometry.hpp"
#include "laws.hpp"

using namespace crackle::fracture;
using namespace laws;

namespace {

// |a - b| within 1e-12 of b, or of 1% of f_t where the curve nears zero at the end of the
// softening: there z(D) ~ 0.6 (1 - D) and its relative value is ill-conditioned in D.
void checkClose(double got, double want) {
  CHECK(std::abs(got - want) <= 1e-12 * std::max(std::abs(want), 1e-2 * kFt));
}

double normalRef(double o, double h) {
  const double o_p = 2 * h * kFt / kPn, o_r = o_p + kGI / (fixture::zIntegralRef() * kFt);
  if (o < 0) return kPn * o / h;
  if (o <= o_p) return (2 * (o / o_p) - (o / o_p) * (o / o_p)) * kFt;
  if (o < o_r) return fixture::zRef((o - o_p) / (o_r - o_p)) * kFt;
  return 0.0;
}

double shearRef(double s, double sigma_n, double h) {
  const double f_s = kC + sigma_n * kTanPhi, f_r = sigma_n * kTanPhi;
  const double s_p = 2 * h * f_s / kPt, s_r = s_p + kGII / (fixture::zIntegralRef() * kC);
  const double a = std::abs(s), sign = s < 0 ? -1.0 : 1.0;
  if (a <= s_p) return (2 * (a / s_p) - (a / s_p) * (a / s_p)) * f_s * sign;
  if (a < s_r) return (f_r + (f_s - f_r) * fixture::zRef((a - s_p) / (s_r - s_p))) * sign;
  return 0.0;  // broken: contact takes over
}

// 50 openings from -o_p/2 to 1.1 o_r, monotonic, both frames and both node orders.
template <class Law>
void normalCurve(double angle, bool reversed) {
  const double h = 0.02;
  auto pair = fixture::makePair(0.05, h, angle, reversed);
  auto law = makeLaw<Law>();
  law.setup(pair.m, {0, 1});
  const double o_p = 2 * h * kFt / kPn, o_r = o_p + kGI / (fixture::zIntegralRef() * kFt);
  std::vector<crackle::Index> broke;
  for (int k = 0; k < 50; ++k) {
    const double o = -0.5 * o_p + (1.1 * o_r + 0.5 * o_p) * k / 49.0;
    const auto t = fixture::impose(pair, law, o, 0.0, broke);
    checkClose(t.sigma, normalRef(o, h));
    CHECK(std::abs(t.tau) <= 1e-12 * kFt);
    CHECK(crackle::measureCrack(pair.m, 0).opening == doctest::Approx(o).epsilon(1e-12));
  }
  REQUIRE(broke.size() == 1);
  CHECK(std::string(crackle::toString(pair.m.cracks.mode[0])) == crackle::toString(crackle::FailureMode::ModeI));
}

// 50 slips, either sign, under a constant compressive normal stress sigma_n.
template <class Law>
void shearCurve(double angle, bool reversed, double sign) {
  const double h = 0.01, sigma_n = 4e6;
  auto pair = fixture::makePair(0.03, h, angle, reversed);
  auto law = makeLaw<Law>();
  law.setup(pair.m, {0, 1});
  const double o = -sigma_n * h / kPn;
  const double s_p = 2 * h * (kC + sigma_n * kTanPhi) / kPt, s_r = s_p + kGII / (fixture::zIntegralRef() * kC);
  std::vector<crackle::Index> broke;
  for (int k = 0; k < 50; ++k) {
    const double s = sign * 1.1 * s_r * k / 49.0;
    const auto t = fixture::impose(pair, law, o, s, broke);
    checkClose(t.tau, shearRef(s, sigma_n, h));
    if (broke.empty()) CHECK(t.sigma == doctest::Approx(-sigma_n).epsilon(1e-12));
  }
  REQUIRE(broke.size() == 1);
  CHECK(std::string(crackle::toString(pair.m.cracks.mode[0])) == crackle::toString(crackle::FailureMode::ModeII));
}

// The undamaged side of a single-mode law: a linear penalty p / h over 50 separations of
// either sign, with no damage and no breakage.
template <class Law>
void linearPenalty(bool normal, double penalty) {
  const double h = 0.02;
  auto pair = fixture::makePair(0.05, h, 0.4);
  auto law = makeLaw<Law>();
  law.setup(pair.m, {0, 1});
  std::vector<crackle::Index> broke;
  for (int k = 0; k < 50; ++k) {
    const double d = -1e-5 + 2e-5 * k / 49.0;
    const auto t = fixture::impose(pair, law, normal ? d : 0.0, normal ? 0.0 : d, broke);
    checkClose(normal ? t.sigma : t.tau, penalty * d / h);
    CHECK(pair.m.cracks.damage[0] == 0.0);
  }
  CHECK(broke.empty());
}

}  // namespace

TEST_CASE("softening integral of z is 0.3863 and matches an independent quadrature") {
  CHECK(softeningIntegral() == doctest::Approx(fixture::zIntegralRef()).epsilon(1e-12));
  CHECK(std::abs(softeningIntegral() - 0.3863) < 5e-5);
  CHECK(softening(0.0) == doctest::Approx(1.0).epsilon(1e-12));
  CHECK(std::abs(softening(1.0)) < 1e-15);
}

TEST_CASE("mode_I_cohesive: traction-separation curve at 50 points") {
  for (bool reversed : {false, true})
    for (double angle : {0.0, 0.7, -2.3}) normalCurve<ModeICohesive>(angle, reversed);
}

TEST_CASE("mode_I_cohesive: shear is the elastic penalty p_t s / h") { linearPenalty<ModeICohesive>(false, kPt); }

TEST_CASE("mode_II_slip_weakening: traction-slip curve at 50 points, both signs") {
  for (bool reversed : {false, true})
    for (double angle : {0.0, 1.1})
      for (double sign : {1.0, -1.0}) shearCurve<ModeIISlipWeakening>(angle, reversed, sign);
}

TEST_CASE("mode_II_slip_weakening: normal penalty in tension and compression") {
  linearPenalty<ModeIISlipWeakening>(true, kPn);
}

TEST_CASE("mixed_mode: pure opening follows Mode I, pure slip under compression Mode II") {
  for (bool reversed : {false, true}) {
    normalCurve<MixedMode>(0.9, reversed);
    for (double sign : {1.0, -1.0}) shearCurve<MixedMode>(-0.6, reversed, sign);
  }
}

TEST_CASE("mixed_mode: one damage scales both tractions on a combined path") {
  const double h = 0.02;
  auto pair = fixture::makePair(0.05, h, 0.25);
  auto law = makeLaw<MixedMode>();
  law.setup(pair.m, {0, 1});
  const double I = fixture::zIntegralRef();
  const double o_p = 2 * h * kFt / kPn, o_len = kGI / (I * kFt);
  const double s_p = 2 * h * kC / kPt, s_len = kGII / (I * kC);  // in tension: no friction
  std::vector<crackle::Index> broke;
  for (int k = 0; k < 50; ++k) {
    const double lambda = 0.9 * k / 49.0;  // (o, s) = lambda (o_p + o_len, s_p + s_len) / sqrt 2
    const double o = lambda * (o_p + o_len) / std::sqrt(2.0), s = lambda * (s_p + s_len) / std::sqrt(2.0);
    const double dI = std::max(0.0, (o - o_p) / o_len), dII = std::max(0.0, (s - s_p) / s_len);
    const double D = std::min(1.0, std::sqrt(dI * dI + dII * dII));
    const double sigma = kFt * fixture::zRef(D) * (o < o_p ? 2 * o / o_p - (o / o_p) * (o / o_p) : 1.0);
    const double tau = kC * fixture::zRef(D) * (s < s_p ? 2 * s / s_p - (s / s_p) * (s / s_p) : 1.0);
    const auto t = fixture::impose(pair, law, o, s, broke);
    if (!broke.empty()) break;
    checkClose(t.sigma, sigma);
    checkClose(t.tau, tau);
    CHECK(std::abs(pair.m.cracks.damage[0] - D) <= 1e-12);
  }
}
