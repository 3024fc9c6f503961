#include "crackle/plugin_export.hpp"
#include "gravity.hpp"
#include "loads.hpp"

CRACKLE_PLUGIN("crackle_loads", "0.1.0")

void crackle_register(crackle::Registry& r) {
  using namespace crackle::loads;
  r.add<InSituStress>();
  r.add<FixedBoundary>();
  r.add<PrescribedVelocity>();
  r.add<BoundaryTraction>();
  r.add<AbsorbingBoundary>();
  r.add<InitialVelocity>();
  r.add<Gravity>();
}
