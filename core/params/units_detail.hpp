#pragma once
// Internals of units.cpp shared with the parameter validator (not part of the installed API).
#include <string_view>

#include "crackle/units.hpp"

namespace crackle::detail {

// "25 MPa" -> {25, "MPa"}; "5" -> {5, ""}. Throws std::invalid_argument without a number.
struct QuantityParts {
  double number = 0.0;
  std::string_view unit;  // trimmed, may be empty
};
QuantityParts splitQuantity(std::string_view text);

// number * unit, in SI. `context` is the whole text, quoted in error messages.
Quantity convert(double number, std::string_view unit, std::string_view context);

// "a pressure", "an angle", ... or "" for a dimension without a common name.
std::string_view dimensionName(const Dimension& dim);

// ASCII letters compared without case: "MPa" and "mpa".
bool equalIgnoringCase(std::string_view a, std::string_view b);

}  // namespace crackle::detail
