// The unit parser (core/src/units.cpp): any text is a unit or quantity, or std::invalid_argument,
// the error its documentation names. What is read must be what was written:
//  - a unit's factor to SI is positive and finite, and a quantity's value finite (splitQuantity
//    refuses a non-finite number, so "1e300 GPa" must not become inf through its unit);
//  - a unit's dimension, written back as text (Dimension::str), reads as the same dimension:
//    exponents that wrapped around in their 8 bits would not.
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <stdexcept>
#include <string_view>

#include "crackle/units.hpp"

namespace {
// Dimension::str() of a parsed unit must parse back to the same dimension; that it does not
// parse at all is as wrong as a different dimension.
bool roundTrips(const crackle::Dimension& dim) {
  if (dim == crackle::Dimension{}) return true;  // "dimensionless" is a word, not a unit
  try {
    return crackle::parseUnit(dim.str()).dim == dim;
  } catch (const std::invalid_argument&) {
    return false;
  }
}
}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  crackle::Unit u;
  bool parsed = true;
  try {
    u = crackle::parseUnit(text);
  } catch (const std::invalid_argument&) {
    parsed = false;
  }
  if (parsed && (!(u.to_si > 0.0) || !std::isfinite(u.to_si) || !roundTrips(u.dim))) std::abort();
  try {
    if (!std::isfinite(crackle::parseQuantity(text).value)) std::abort();
  } catch (const std::invalid_argument&) {
  }
  return 0;
}
