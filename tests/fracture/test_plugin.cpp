// The plugin library: loads, registers the three crack laws with their parameters, and makes
// working objects through the registry.
#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>

#include "crackle/bulk_law.hpp"
#include "crackle/crack_law.hpp"
#include "fixture.hpp"
#include "mode_I_cohesive.hpp"

TEST_CASE("libcrackle_fracture registers mode_I_cohesive, mode_II_slip_weakening, mixed_mode") {
  crackle::Registry registry;
  crackle::PluginLoader loader(registry);
  loader.loadLibrary(std::string(CRACKLE_BINARY_DIR) + "/lib/crackle/libcrackle_fracture.so");
  const auto laws = registry.ofKind("crack_law");
  std::vector<std::string> names;
  for (const auto* t : laws) names.push_back(t->name);
  std::sort(names.begin(), names.end());
  CHECK(names == std::vector<std::string>{"mixed_mode", "mode_II_slip_weakening", "mode_I_cohesive"});

  const crackle::TypeEntry* mixed = registry.find("crack_law", "mixed_mode");
  REQUIRE(mixed);
  for (const char* key : {"tensile_strength", "cohesion", "friction_angle", "G_I", "G_II", "normal_penalty",
                          "shear_penalty", "penalty_factor"})
    CHECK_MESSAGE(mixed->params.find(key) != nullptr, std::string(key));
  CHECK(mixed->params.find("friction_angle")->unit == "deg");
  CHECK(mixed->params.find("tensile_strength")->required);

  // Made through the registry, it is a CrackLaw that works on the model.
  const auto p = fixture::params(mixed->params, "{tensile_strength: 2 MPa, cohesion: 4 MPa, G_I: 10, G_II: 30}");
  auto law = registry.create<crackle::CrackLaw>("mixed_mode", p, "rock");
  REQUIRE(dynamic_cast<crackle::CrackLaw*>(law.get()));
  auto pair = fixture::makePair(0.02, 0.01);
  // No penalties given: penalty_factor (10) times E, which needs a bulk law; none here.
  CHECK_THROWS_AS(law->setup(pair.m, {0, 1}), crackle::InputError);
}

namespace {
// A bulk law known only by its Young's modulus: the crack law reads nothing else.
class ModulusOnly final : public crackle::BulkLaw {
 public:
  explicit ModulusOnly(double E) : E_(E) {}
  double density() const override { return 2700.0; }
  double youngsModulus() const override { return E_; }
  double pWaveSpeed() const override { return std::sqrt(E_ / 2700.0); }
  double sWaveSpeed() const override { return std::sqrt(0.4 * E_ / 2700.0); }
  double stableTimeStep(const crackle::Model&, crackle::Range, crackle::Index&) const override { return 1.0; }
  crackle::Index addForces(crackle::Model&, crackle::Range) const override { return 0; }
  double strainEnergy(const crackle::Model&, crackle::Range) const override { return 0.0; }
  void stress(const crackle::Model&, crackle::Range, double*) const override {}

 private:
  double E_;
};
}  // namespace

TEST_CASE("penalties left out are penalty_factor times the larger adjacent E") {
  ModulusOnly soft(10e9), stiff(40e9);
  auto pair = fixture::makePair(0.02, 0.01);
  pair.m.materials.resize(2);
  pair.m.materials[0].law = &soft;
  pair.m.materials[1].law = &stiff;
  pair.m.triangles.material = {0, 1};
  crackle::fracture::ModeICohesive law(fixture::params(crackle::fracture::ModeICohesive::validParams(),
                                                       "{tensile_strength: 3 MPa, G_I: 15, penalty_factor: 25, "
                                                       "shear_penalty: 123 GPa}"));
  law.setup(pair.m, {0, 1});
  // Held as stiffness over size, k = p / h, with h = 0.01 m.
  CHECK(law.elementData().stiffness[0].k_n == doctest::Approx(25 * 40e9 / 0.01).epsilon(1e-15));
  CHECK(law.elementData().stiffness[0].k_t == doctest::Approx(123e9 / 0.01).epsilon(1e-15));
  CHECK(law.elementData().stiffness[0].c_n * law.elementData().stiffness[0].k_n == doctest::Approx(1.0).epsilon(1e-15));
}
