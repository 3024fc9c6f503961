// Damage history: never heals under unloading and reloading; the mixed-mode element breaks
// where D_I^2 + D_II^2 first reaches 1.
#include <doctest/doctest.h>

#include "laws.hpp"

using namespace laws;

TEST_CASE("damage never heals: unloading and reloading keep the damage reached") {
  const double h = 0.02;
  auto law = makeLaw<MixedMode>();
  auto pair = fixture::makePair(0.04, h, 1.3);
  law.setup(pair.m, {0, 1});
  const double o_p = 2 * h * kFt / kPn, o_len = kGI / (kFt * fixture::zIntegralRef());
  // Open to D = 0.4, close into compression, reopen to D = 0.7, close, reopen until broken.
  const double turning[] = {o_p + 0.4 * o_len, -0.5 * o_p, o_p + 0.7 * o_len, 0.2 * o_p, o_p + 1.05 * o_len};
  std::vector<crackle::Index> broke;
  double o = 0.0, reached = 0.0, previous_damage = 0.0;
  for (double target : turning) {
    const int steps = 400;
    const double from = o;
    for (int k = 1; k <= steps; ++k) {
      o = from + (target - from) * k / steps;
      const auto t = fixture::impose(pair, law, o, 0.0, broke);
      if (!broke.empty()) break;
      const double damage = pair.m.cracks.damage[0];
      CHECK(damage >= previous_damage);  // never decreases
      previous_damage = damage;
      const double current = std::max(0.0, (o - o_p) / o_len);
      reached = std::max(reached, current);
      CHECK(damage == doctest::Approx(reached).epsilon(1e-12));
      // Below the damage reached the element unloads along f_t z(D_reached) times the
      // pre-peak shape: a weaker element, never the intact curve again.
      const double shape = o < 0 ? 0.0 : (o < o_p ? 2 * o / o_p - (o / o_p) * (o / o_p) : 1.0);
      const double want = o < 0 ? kPn * o / h : kFt * fixture::zRef(reached) * shape;
      CHECK(std::abs(t.sigma - want) <= 1e-12 * std::max(std::abs(want), 1e-2 * kFt));
    }
  }
  REQUIRE(broke.size() == 1);
  // It broke when reopened past o_r, not before.
  CHECK(o >= o_p + o_len);
  const double last_increment = (turning[4] - turning[3]) / 400;
  CHECK(o < o_p + o_len + 1.0001 * last_increment);
}

TEST_CASE("mixed_mode breaks where D_I^2 + D_II^2 first reaches 1, within one increment") {
  const double h = 0.02;
  const double I = fixture::zIntegralRef();
  const double o_p = 2 * h * kFt / kPn, o_len = kGI / (I * kFt);
  const double s_p = 2 * h * kC / kPt, s_len = kGII / (I * kC);
  for (double angle : {0.2, 0.6, 1.0}) {  // path direction in the (o/o_r, s/s_r) plane
    CAPTURE(angle);
    auto law = makeLaw<MixedMode>();
    auto pair = fixture::makePair(0.04, h, -0.4);
    law.setup(pair.m, {0, 1});
    const double dir_o = std::cos(angle) * (o_p + o_len), dir_s = std::sin(angle) * (s_p + s_len);
    auto criterion = [&](double lambda) {
      const double dI = std::max(0.0, (lambda * dir_o - o_p) / o_len);
      const double dII = std::max(0.0, (lambda * dir_s - s_p) / s_len);
      return dI * dI + dII * dII;
    };
    // lambda* where the criterion reaches 1, by bisection (it grows monotonically).
    double lo = 0.0, hi = 2.0;
    for (int i = 0; i < 200; ++i) (criterion(0.5 * (lo + hi)) < 1.0 ? lo : hi) = 0.5 * (lo + hi);
    const double lambda_star = hi;
    const double increment = 1e-3;
    std::vector<crackle::Index> broke;
    int k = 0;
    while (broke.empty() && k < 5000) {
      ++k;
      fixture::impose(pair, law, k * increment * dir_o, k * increment * dir_s, broke);
    }
    REQUIRE(broke.size() == 1);
    CHECK(k * increment >= lambda_star);
    CHECK((k - 1) * increment < lambda_star);
    CHECK(std::string(crackle::toString(pair.m.cracks.mode[0])) == crackle::toString(crackle::FailureMode::Mixed));
    const double dI = pair.m.cracks.damage_I[0], dII = pair.m.cracks.damage_II[0];
    CHECK(dI * dI + dII * dII >= 1.0);
    CHECK(pair.m.cracks.damage[0] == 1.0);
    CHECK(pair.m.cracks.t_break[0] == pair.m.time);
  }
}

TEST_CASE("a broken element carries no force and stays broken") {
  auto law = makeLaw<ModeICohesive>();
  auto pair = fixture::makePair(0.04, 0.02);
  law.setup(pair.m, {0, 1});
  pair.m.time = 1.25e-3;
  std::vector<crackle::Index> broke;
  const double o_r = 2 * 0.02 * kFt / kPn + kGI / (kFt * fixture::zIntegralRef());
  fixture::impose(pair, law, 1.01 * o_r, 0.0, broke);
  REQUIRE(broke.size() == 1);
  CHECK(pair.m.cracks.t_break[0] == 1.25e-3);
  // Pushed back into compression: no penalty any more (contact's business), no second event.
  const auto t = fixture::impose(pair, law, -1e-4, 0.0, broke);
  CHECK(t.sigma == 0.0);
  CHECK(broke.size() == 1);
  CHECK(pair.m.cracks.broken[0] == 1);
}
