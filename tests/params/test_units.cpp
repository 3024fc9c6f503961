// Units: every symbol's factor against its definition, compounds, and the refusals.
#include <doctest/doctest.h>

#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>

#include "crackle/units.hpp"

using crackle::Dimension;
using crackle::parseQuantity;
using crackle::parseUnit;

namespace {
constexpr double kRel = 1e-15;
constexpr Dimension kLength{1, 0, 0, 0}, kMass{0, 1, 0, 0}, kTime{0, 0, 1, 0}, kAngle{0, 0, 0, 1};
constexpr Dimension kPressure{-1, 1, -2, 0}, kForce{1, 1, -2, 0}, kEnergy{2, 1, -2, 0}, kPower{2, 1, -3, 0};

void checkUnit(const char* text, double to_si, Dimension dim) {
  CAPTURE(text);
  const crackle::Unit u = parseUnit(text);
  CHECK(u.to_si == doctest::Approx(to_si).epsilon(kRel));
  CHECK(u.dim == dim);
}

std::string messageOf(const char* text) {
  try {
    parseQuantity(text);
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "";
}
}  // namespace

TEST_CASE("base symbols and prefixes") {
  checkUnit("m", 1.0, kLength);
  checkUnit("mm", 1e-3, kLength);
  checkUnit("cm", 1e-2, kLength);
  checkUnit("km", 1e3, kLength);
  checkUnit("um", 1e-6, kLength);
  checkUnit("\xC2\xB5m", 1e-6, kLength);
  checkUnit("nm", 1e-9, kLength);
  checkUnit("g", 1e-3, kMass);
  checkUnit("kg", 1.0, kMass);
  checkUnit("s", 1.0, kTime);
  checkUnit("ms", 1e-3, kTime);
  checkUnit("us", 1e-6, kTime);
  checkUnit("Pa", 1.0, kPressure);
  checkUnit("kPa", 1e3, kPressure);
  checkUnit("MPa", 1e6, kPressure);
  checkUnit("GPa", 1e9, kPressure);
  checkUnit("N", 1.0, kForce);
  checkUnit("kN", 1e3, kForce);
  checkUnit("MN", 1e6, kForce);
  checkUnit("J", 1.0, kEnergy);
  checkUnit("mJ", 1e-3, kEnergy);
  checkUnit("kJ", 1e3, kEnergy);
  checkUnit("MJ", 1e6, kEnergy);
  checkUnit("W", 1.0, kPower);
  checkUnit("kW", 1e3, kPower);
  checkUnit("Hz", 1.0, Dimension{0, 0, -1, 0});
  checkUnit("kHz", 1e3, Dimension{0, 0, -1, 0});
}

TEST_CASE("whole symbols win over prefixes") {
  checkUnit("min", 60.0, kTime);
  checkUnit("h", 3600.0, kTime);
  checkUnit("day", 86400.0, kTime);
  checkUnit("bar", 1e5, kPressure);
  checkUnit("psi", 6894.757293168361, kPressure);  // 0.45359237 kg * 9.80665 m/s^2 / (0.0254 m)^2
  checkUnit("L", 1e-3, Dimension{3, 0, 0, 0});
  checkUnit("mL", 1e-6, Dimension{3, 0, 0, 0});
  checkUnit("deg", std::numbers::pi / 180.0, kAngle);
  checkUnit("rad", 1.0, kAngle);
  checkUnit("cP", 1e-3, Dimension{-1, 1, -1, 0});
  checkUnit("", 1.0, Dimension{});
}

TEST_CASE("compound units") {
  checkUnit("J/m^2", 1.0, Dimension{0, 1, -2, 0});
  checkUnit("kg/m^3", 1.0, Dimension{-3, 1, 0, 0});
  checkUnit("g/cm^3", 1e3, Dimension{-3, 1, 0, 0});
  checkUnit("m^2/s", 1.0, Dimension{2, 0, -1, 0});
  checkUnit("m/s", 1.0, Dimension{1, 0, -1, 0});
  checkUnit("km/h", 1e3 / 3600.0, Dimension{1, 0, -1, 0});
  checkUnit("m^3/s", 1.0, Dimension{3, 0, -1, 0});
  checkUnit("L/min", 1e-3 / 60.0, Dimension{3, 0, -1, 0});
  checkUnit("Pa.s", 1.0, Dimension{-1, 1, -1, 0});
  checkUnit("Pa s", 1.0, Dimension{-1, 1, -1, 0});
  checkUnit("Pa*s", 1.0, Dimension{-1, 1, -1, 0});
  checkUnit("mPa.s", 1e-3, Dimension{-1, 1, -1, 0});
  checkUnit("1/s", 1.0, Dimension{0, 0, -1, 0});
  checkUnit("m s^-2", 1.0, Dimension{1, 0, -2, 0});
  checkUnit("m^(-1)", 1.0, Dimension{-1, 0, 0, 0});
  checkUnit("kg/m/s", 1.0, Dimension{-1, 1, -1, 0});  // left to right: kg m^-1 s^-1
  checkUnit("m\xC2\xB2", 1.0, Dimension{2, 0, 0, 0});
  checkUnit("mm^3", 1e-9, Dimension{3, 0, 0, 0});
  checkUnit("MPa/km", 1e3, Dimension{-2, 1, -2, 0});
}

TEST_CASE("quantities") {
  const auto q = parseQuantity("25 MPa");
  CHECK(q.value == 25e6);
  CHECK(q.dim == kPressure);
  CHECK(q.has_unit);
  CHECK(parseQuantity("3.8 ms").value == doctest::Approx(3.8e-3).epsilon(kRel));
  CHECK(parseQuantity("3.8ms").value == doctest::Approx(3.8e-3).epsilon(kRel));
  CHECK(parseQuantity("10 J/m^2").value == 10.0);
  CHECK(parseQuantity("30 deg").value == doctest::Approx(std::numbers::pi / 6).epsilon(kRel));
  CHECK(parseQuantity("1e-4 m^2/s").value == doctest::Approx(1e-4).epsilon(kRel));
  CHECK(parseQuantity("-2.5 kN").value == -2500.0);
  CHECK(parseQuantity("+7").value == 7.0);
  const auto bare = parseQuantity("  5 ");
  CHECK(bare.value == 5.0);
  CHECK_FALSE(bare.has_unit);
  CHECK(bare.dim == Dimension{});
}

TEST_CASE("dimension arithmetic and text") {
  CHECK(kPressure.str() == "kg m^-1 s^-2");
  CHECK(Dimension{}.str() == "dimensionless");
  CHECK(kAngle.str() == "rad");
  CHECK((kForce / kLength.pow(2)) == kPressure);
  CHECK((kPressure * kLength.pow(3)) == kEnergy);
  CHECK(kLength.pow(-2).str() == "m^-2");
}

TEST_CASE("refusals name what could not be read") {
  CHECK(messageOf("25 Mpa") == "unknown unit 'Mpa' in '25 Mpa' (did you mean 'MPa'?)");
  CHECK(messageOf("2 gpa") == "unknown unit 'gpa' in '2 gpa' (did you mean 'GPa'?)");
  CHECK(messageOf("1 kq/m^3").find("unknown unit 'kq'") != std::string::npos);
  CHECK(messageOf("MPa").find("expected a number") != std::string::npos);
  CHECK(messageOf("").find("expected a number") != std::string::npos);
  CHECK(messageOf("nan").find("finite") != std::string::npos);
  CHECK(messageOf("1 m^x").find("exponent") != std::string::npos);
  CHECK(messageOf("1 m/").find("missing unit") != std::string::npos);
  CHECK(messageOf("1 /s").find("missing unit before") != std::string::npos);
  CHECK(messageOf("1 m//s").find("missing unit before") != std::string::npos);
  CHECK(messageOf("1 m#").find("unexpected character '#'") != std::string::npos);
  CHECK(messageOf("1 Pas").find("unknown unit 'Pas'") != std::string::npos);
  CHECK(messageOf("1 kh").find("unknown unit 'kh'") != std::string::npos);  // no prefix on hours
  CHECK_THROWS_AS(parseUnit("furlong"), std::invalid_argument);
}

// Found by tests/fuzz/fuzz_units: a unit whose factor or exponents leave what a double and an
// 8-bit exponent hold was read as inf, 0 or another dimension, silently.
TEST_CASE("a quantity out of the range of a double through its unit is refused, not inf or 0") {
  CHECK(messageOf("1e300 GPa") == "number out of range in '1e300 GPa'");
  CHECK(messageOf("1e-320 nPa") == "number out of range in '1e-320 nPa'");          // 1e-329: 0
  CHECK(parseQuantity("1e290 GPa").value == doctest::Approx(1e299).epsilon(kRel));  // still in range
  CHECK(parseQuantity("0 GPa").value == 0.0);
  // Dimensionless, 1e480 and 1e-360.
  CHECK_THROWS_WITH_AS(parseUnit("Tm^20/m^20 Tm^20/m^20"), "unit factor out of range in 'Tm^20/m^20 Tm^20/m^20'",
                       std::invalid_argument);
  CHECK_THROWS_AS(parseUnit("nm^20/m^20 nm^20/m^20"), std::invalid_argument);
  CHECK(parseUnit("Tm^20/m^20").to_si == doctest::Approx(1e240).epsilon(kRel));
}

TEST_CASE("a unit's exponents stay within +-20 rather than wrap round into another dimension") {
  // 13 x m^20 - m^5 would be m^255, which 8 bits hold as m^-1 (kg m^255 s^-2 read as a pressure).
  std::string wrapped = "kg";
  for (int i = 0; i < 13; ++i) wrapped += " m^20";
  wrapped += " m^-5 s^-2";
  CHECK_THROWS_WITH_AS(parseUnit(wrapped), ("an exponent of the unit beyond +-20 in '" + wrapped + "'").c_str(),
                       std::invalid_argument);
  CHECK(parseUnit("m^20").dim == kLength.pow(20));
  CHECK(parseUnit("m^10 m^10").dim == kLength.pow(20));
  CHECK_THROWS_AS(parseUnit("m^20 m"), std::invalid_argument);
}
