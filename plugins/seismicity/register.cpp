#include "crackle/plugin_export.hpp"
#include "crackle/post.hpp"
#include "seismicity.hpp"

CRACKLE_PLUGIN("crackle_seismicity", "0.1.0")

void crackle_register(crackle::Registry& r) {
  using namespace crackle::seismicity;
  r.add<CrackBreak>();
  r.add<SpatialClustering>();
  r.add<KdeTemporalClustering>();
  r.add<EquivalentEventsPost>();
  r.add<BValuePost>();
  r.add<DValuePost>();
  r.add<FmdFigure>();
  r.add<DensityFigure>();
  r.add<FractureMapFigure>();
  r.add<CorrelationFigure>();
  // Every breaking crack element is an event: a scene with cracks and no `events:` block gets it.
  r.setDefaultType(crackle::EventDetector::kKind, CrackBreak::kType);
  // The pipeline of a scene's `post:` (its default when none is given) runs after the run.
  r.setPostRunStage({{}, {}, &crackle::validatePipeline, &crackle::postProcessRun, &crackle::postProcessCatalog});
}
