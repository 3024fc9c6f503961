#pragma once
// The neo-Hookean force loop, vectorised: triangles in groups of the vector width, each lane
// computing the scalar loop's operations in its order (no fused multiply-add; ln J by the same
// std::log1p, lane by lane), so that the forces are the scalar loop's bit for bit. The nodes are
// gathered and the forces scattered lane by lane, in triangle order.
#include "crackle/model.hpp"

namespace crackle::elastic {

struct NeoHookeanConstants {
  double lambda, mu;
  double damp;  // xi sqrt(E rho): eta = h damp
};

// Adds the forces of the triangles of `r` (and their viscous forces when `damped`, with the initial
// stress when `prestressed`); returns the number of inverted triangles (J <= 0).
Index neoHookeanForcesVector(Model& m, Range r, const NeoHookeanConstants& c, bool damped, bool prestressed);

}  // namespace crackle::elastic
