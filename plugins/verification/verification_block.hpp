#pragma once
// summary.json's `verification` object, one schema for every monitor: what `crackle sweep`
// reads (quantity, measured, expected, error) plus the monitor's own details.
#include <cmath>
#include <nlohmann/json.hpp>
#include <string>

namespace crackle::verification {

inline nlohmann::json verificationBlock(const std::string& quantity, double measured, double expected,
                                        const std::string& unit, const nlohmann::json& details) {
  const double error = measured / expected - 1.0;
  nlohmann::json v = {{"quantity", quantity}, {"measured", measured},         {"expected", expected},
                      {"error", error},       {"abs_error", std::abs(error)}, {"unit", unit}};
  v.update(details);
  return v;
}

}  // namespace crackle::verification
