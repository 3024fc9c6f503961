#include "fluid_input.hpp"

#include <cstdio>

namespace crackle::fluid {

void requireNonNegativeHistory(const Params& driver) {
  if (!driver.has("history")) return;
  const Params& h = driver.block("history");
  const std::string what = driver.has("rate") ? "rate" : "pressure";
  const std::string path = h.dottedPath();
  if (h.string("shape") == "ricker")
    throw InputError(h.place("shape"), "'" + path + ".shape': a ricker history swings below 0, and the " + what +
                                           " it multiplies may fall to 0 (a shut-in), never below");
  if (h.string("shape") != "table") return;
  const std::vector<double>& values = h.realList("values");
  for (std::size_t k = 0; k < values.size(); ++k)
    if (!(values[k] >= 0.0)) {
      char text[64];
      std::snprintf(text, sizeof text, "%g", values[k]);
      throw InputError(h.place("values"), "'" + path + ".values' entry " + std::to_string(k) + " = " + text +
                                              " is below 0: the factor on the " + what +
                                              " may fall to 0 (a shut-in), never below (a negative " + what +
                                              " would withdraw fluid the driver never had)");
    }
}

}  // namespace crackle::fluid
