#pragma once
// Opening and slip of crack elements measured from the current node positions, for outputs,
// event detectors and fluid drivers. They are not kept in the registry (the crack laws' loop
// would write two arrays on every step, and a stored copy goes stale); broken elements are
// measured like the others.
#include "crackle/model.hpp"

namespace crackle {

struct CrackMeasure {
  double opening, slip;  // at the element centre: normal (out of A, positive apart) and tangential
};

// Element e in the frame of its current midline (the mean of its two faces), the normal
// pointing out of triangle A (physics.md section 3).
CrackMeasure measureCrack(const Model& m, Index e);

// Area between the faces of element e (m^2 per metre): the polygon a1 a2 b2 b1, at least zero
// (faces pressed into each other hold no fluid).
double crackArea(const Model& m, Index e);

}  // namespace crackle
