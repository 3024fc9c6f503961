// The run-time switch of the vectorised loops, and the instruction set Highway dispatches to.
#undef HWY_TARGET_INCLUDE
#define HWY_TARGET_INCLUDE "vector_loops.cpp"
#include <hwy/foreach_target.h>  // IWYU pragma: keep
// The include above compiles this file once per target.
#include <hwy/highway.h>

HWY_BEFORE_NAMESPACE();
namespace crackle::HWY_NAMESPACE {
const char* TargetOfThisCode() { return hwy::TargetName(HWY_TARGET); }
}  // namespace crackle::HWY_NAMESPACE
HWY_AFTER_NAMESPACE();

#if HWY_ONCE
#include <atomic>
#include <cstdlib>
#include <cstring>

#include "crackle/vector_loops.hpp"

namespace crackle {
namespace {
std::atomic<bool>& vectorSwitch() {
  static std::atomic<bool> on{[] {
    const char* env = std::getenv("CRACKLE_VECTOR_LOOPS");
    return !(env && std::strcmp(env, "0") == 0);
  }()};
  return on;
}
}  // namespace

HWY_EXPORT(TargetOfThisCode);

bool vectorLoops() { return vectorSwitch().load(std::memory_order_relaxed); }
void setVectorLoops(bool on) { vectorSwitch().store(on, std::memory_order_relaxed); }
const char* vectorTarget() { return HWY_DYNAMIC_DISPATCH(TargetOfThisCode)(); }

}  // namespace crackle
#endif
