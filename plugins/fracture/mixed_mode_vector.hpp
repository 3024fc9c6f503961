#pragma once
// The mixed-mode law's element loop, vectorised: elements in groups of the vector width, their
// tractions computed lane by lane with the same operations in the same order as the scalar
// loop (no fused multiply-add), so that forces, damage and events are bit for bit the scalar
// loop's. Pre-peak, compression and broken elements are masks; an element with damage (the
// few in a process zone, which soften and may break) and the range's last elements run the
// scalar loop, in their place in element order.
#include <vector>

#include "mixed_mode.hpp"

namespace crackle::fracture {

// Runs `law` over the elements of `r` (without track_work), at the processor's best instruction set.
void mixedModeForcesVector(Model& m, Range r, CrackElementData& data, const MixedMode::Point& law,
                           std::vector<Index>& broke);

// The scalar loop over `r`, the reference that the vectorised one falls back to.
void mixedModeForcesScalar(Model& m, Range r, CrackElementData& data, const MixedMode::Point& law,
                           std::vector<Index>& broke);

}  // namespace crackle::fracture
