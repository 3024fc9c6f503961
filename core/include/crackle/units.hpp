#pragma once
// Physical quantities written in a scene: "25 MPa", "3.8 ms", "10 J/m^2", "30 deg".
#include <cstdint>
#include <string>
#include <string_view>

namespace crackle {

// Exponents of the base dimensions. Angle is kept apart from "dimensionless" so that
// "friction_angle: 30 MPa" is refused.
struct Dimension {
  std::int8_t length = 0, mass = 0, time = 0, angle = 0;
  friend bool operator==(const Dimension&, const Dimension&) = default;
  Dimension operator*(const Dimension& o) const;
  Dimension operator/(const Dimension& o) const;
  Dimension pow(int n) const;
  std::string str() const;  // e.g. "kg m^-1 s^-2"; "dimensionless"
};

// A unit: the factor to SI and its dimension. "MPa" -> {1e6, kg m^-1 s^-2}.
struct Unit {
  double to_si = 1.0;
  Dimension dim;
};

// Parses a unit expression: products (`*`, space or `.`), one or more `/`, powers `^n`
// (negative allowed), SI prefixes (n, u, m, c, k, M, G, T) on the base symbols
// m, g, s, Pa, N, J, W, Hz, and the symbols rad, deg, min, h, day, L, bar, psi.
// An empty string is dimensionless. Throws std::invalid_argument with a readable message.
Unit parseUnit(std::string_view text);

// A number with an optional unit. `has_unit` false means the text was a bare number.
struct Quantity {
  double value = 0.0;  // in SI when has_unit, else as written
  Dimension dim;
  bool has_unit = false;
};

// "25 MPa" -> {25e6, pressure, true}; "5" -> {5, {}, false}; "1e-4 m^2/s".
// Throws std::invalid_argument naming what could not be read.
Quantity parseQuantity(std::string_view text);

}  // namespace crackle
