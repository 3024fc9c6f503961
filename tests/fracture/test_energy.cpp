// Energy dissipated by one crack element driven quasi-statically through its whole softening
// branch: work = sum of force . displacement increment (trapezoid rule), per unit crack area.
#include <doctest/doctest.h>

#include "crackle/sdk/cohesive_mode_I.hpp"
#include "laws.hpp"

using namespace laws;

namespace {

struct Work {
  double pre_peak = 0.0, softening = 0.0;  // per unit area
  bool broke = false;
};

// Drives (o, s) linearly from `from` to `to` in `steps` increments and adds the work done on B
// by the prescribed motion to `acc` (to its softening part when `softening`). For shear, the
// friction share f_r is taken out, so that the sum is the work above friction.
template <class Law>
void drive(fixture::Pair& pair, const Law& law, double o0, double o1, double s0, double s1, int steps, double f_r,
           bool softening, Work& acc) {
  std::vector<crackle::Index> broke;
  auto prev = fixture::impose(pair, law, o0, s0, broke);
  for (int k = 1; k <= steps; ++k) {
    const double o = o0 + (o1 - o0) * k / steps, s = s0 + (s1 - s0) * k / steps;
    const auto now = fixture::impose(pair, law, o, s, broke);
    const double w =
        0.5 * (prev.sigma + now.sigma) * (o1 - o0) / steps + (0.5 * (prev.tau + now.tau) - f_r) * (s1 - s0) / steps;
    (softening ? acc.softening : acc.pre_peak) += w;
    prev = now;
  }
  acc.broke = acc.broke || !broke.empty();
}

template <class Law>
void pullApart(double h, double penalty) {
  CAPTURE(h);
  CAPTURE(penalty);
  const std::string p = "normal_penalty: " + std::to_string(penalty) + ", shear_penalty: 200 GPa";
  auto law = makeLaw<Law>(p);
  auto pair = fixture::makePair(1.5 * h, h, 0.3);
  law.setup(pair.m, {0, 1});
  const double o_p = 2 * h * kFt / penalty, o_r = o_p + kGI / (kFt * fixture::zIntegralRef());
  Work w;
  drive(pair, law, 0.0, o_p, 0.0, 0.0, 200, 0.0, false, w);
  CHECK_FALSE(w.broke);
  drive(pair, law, o_p, o_r, 0.0, 0.0, 2000, 0.0, true, w);
  drive(pair, law, o_r, 1.01 * o_r, 0.0, 0.0, 1, 0.0, true, w);  // past o_r: broken, no force
  CHECK(w.broke);
  CHECK(w.softening == doctest::Approx(kGI).epsilon(0.02));
  // Before the peak the curve stores (2/3) f_t o_p, all of it lost when the element breaks.
  CHECK(w.pre_peak == doctest::Approx(2.0 / 3.0 * kFt * o_p).epsilon(0.02));
}

template <class Law>
void shearOff(double h) {
  CAPTURE(h);
  auto law = makeLaw<Law>();
  auto pair = fixture::makePair(1.5 * h, h, -0.8);
  law.setup(pair.m, {0, 1});
  const double sigma_n = 6e6, o = -sigma_n * h / kPn, f_r = sigma_n * kTanPhi;
  const double s_p = 2 * h * (kC + f_r) / kPt, s_r = s_p + kGII / (kC * fixture::zIntegralRef());
  Work w;
  drive(pair, law, o, o, 0.0, s_p, 200, 0.0, false, w);
  CHECK_FALSE(w.broke);
  drive(pair, law, o, o, s_p, s_r, 2000, f_r, true, w);
  CHECK(w.softening == doctest::Approx(kGII).epsilon(0.02));
  drive(pair, law, o, o, s_r, 1.01 * s_r, 1, 0.0, false, w);
  CHECK(w.broke);
}

// A softening curve with a parameter of its own, as a researcher writes one with the SDK:
// z(D) = (exp(-k D) - exp(-k)) / (1 - exp(-k)), its integral 1/k - exp(-k) / (1 - exp(-k)).
struct ExponentialCurve {
  static void declareParams(crackle::ParamSpec& s) {
    s.real("decay", 5.0, "", "k, how fast the traction falls with damage").above(0).atMost(50);
  }
  ExponentialCurve() = default;
  explicit ExponentialCurve(const crackle::Params& p) : k(p.real("decay")) {}
  double operator()(double D) const { return (std::exp(-k * D) - std::exp(-k)) / (1 - std::exp(-k)); }
  double integral() const { return 1 / k - std::exp(-k) / (1 - std::exp(-k)); }
  double k = 5.0;
};
class ExponentialSoftening final : public CohesiveModeI<ExponentialCurve> {
 public:
  static crackle::ParamSpec validParams() {
    crackle::ParamSpec s("exponential softening");
    declareParams(s);
    return s;
  }
  explicit ExponentialSoftening(const crackle::Params& p) : CohesiveModeI(p) {}
};

}  // namespace

TEST_CASE("a softening curve with its own parameter: declared with the law, read, and G_I dissipated for each value") {
  const crackle::ParamSpec spec = ExponentialSoftening::validParams();
  REQUIRE(spec.find("decay") != nullptr);
  CHECK_THROWS_WITH_AS(fixture::params(spec, "{tensile_strength: 5 MPa, G_I: 20 J/m^2, decay: -1}"),
                       doctest::Contains("'law.decay' = -1 is out of range"), crackle::InputError);
  const double h = 0.02;
  for (double k : {1.0, 8.0}) {
    CAPTURE(k);
    ExponentialSoftening law(fixture::params(
        spec, "{tensile_strength: 5 MPa, G_I: 20 J/m^2, normal_penalty: 300 GPa, shear_penalty: 200 GPa, decay: " +
                  std::to_string(k) + "}"));
    auto pair = fixture::makePair(1.5 * h, h, 0.3);
    law.setup(pair.m, {0, 1});
    const double integral = 1 / k - std::exp(-k) / (1 - std::exp(-k));
    const double o_p = 2 * h * kFt / kPn, o_r = o_p + kGI / (kFt * integral);
    // Half-way through the softening branch the traction is f_t z(1/2).
    std::vector<crackle::Index> broke;
    const double z_half = (std::exp(-k / 2) - std::exp(-k)) / (1 - std::exp(-k));
    fixture::impose(pair, law, o_p, 0.0, broke);
    CHECK(fixture::impose(pair, law, 0.5 * (o_p + o_r), 0.0, broke).sigma ==
          doctest::Approx(kFt * z_half).epsilon(1e-6));
    auto fresh = fixture::makePair(1.5 * h, h, 0.3);
    law.setup(fresh.m, {0, 1});
    Work w;
    drive(fresh, law, 0.0, o_p, 0.0, 0.0, 200, 0.0, false, w);
    drive(fresh, law, o_p, o_r, 0.0, 0.0, 4000, 0.0, true, w);
    drive(fresh, law, o_r, 1.01 * o_r, 0.0, 0.0, 1, 0.0, true, w);
    CHECK(w.broke);
    CHECK(w.softening == doctest::Approx(kGI).epsilon(0.01));
  }
}

TEST_CASE("pull-apart dissipates G_I per unit area over the softening branch") {
  for (double h : {0.005, 0.02, 0.08})
    for (double penalty : {3e11, 3e12}) {
      pullApart<ModeICohesive>(h, penalty);
      pullApart<MixedMode>(h, penalty);
    }
}

TEST_CASE("shear under constant normal stress dissipates G_II above friction") {
  for (double h : {0.005, 0.02, 0.08}) {
    shearOff<ModeIISlipWeakening>(h);
    shearOff<MixedMode>(h);
  }
}
