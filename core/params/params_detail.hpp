#pragma once
// Internals shared by params.cpp, params_validate.cpp and params_doc.cpp.
#include <string>

#include "crackle/params.hpp"

namespace crackle::detail {

// Shortest text that reads back to the same double: 25000000 -> "2.5e7", 0.5 -> "0.5".
std::string formatNumber(double x);

// A Block declared with `always` keeps that flag as its default_value (a bool true): a block
// has no value of its own to default to.
inline bool blockAlwaysPresent(const ParamDecl& d) {
  const bool* always = std::get_if<bool>(&d.default_value);
  return d.type == ParamType::Block && always && *always;
}

bool hasRequired(const ParamSpec& spec);

}  // namespace crackle::detail
