#pragma once
// Checks both fluid drivers make of their input before the first step (docs/fluid.md).
#include "crackle/params.hpp"

namespace crackle::fluid {

// The driver's `history` multiplies a rate or a pressure, both at least 0: it may fall to 0 (a
// shut-in), never below. A table's values are checked one by one (the entry is named); a
// ricker wavelet, which swings below 0, is refused.
void requireNonNegativeHistory(const Params& driver);

}  // namespace crackle::fluid
