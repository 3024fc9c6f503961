// Compiled once per instruction set by Highway's foreach_target; measureCeilings dispatches to the
// processor's best.
#undef HWY_TARGET_INCLUDE
#define HWY_TARGET_INCLUDE "peak_probe.cpp"
#include <hwy/foreach_target.h>  // IWYU pragma: keep
// The include above compiles this file once per target.
#include <hwy/highway.h>

#include <algorithm>
#include <chrono>
#include <vector>

#include "peak_probe.hpp"

HWY_BEFORE_NAMESPACE();
namespace crackle::cli::HWY_NAMESPACE {
namespace hn = hwy::HWY_NAMESPACE;

namespace {
double seconds(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}
}  // namespace

// Twelve independent chains of multiply-adds (enough to cover the latency of two FMA units), so
// that the rate is the units' throughput; the fastest of five repetitions.
double PeakGflops() {
  const hn::ScalableTag<double> d;
  constexpr int kChains = 12;
  constexpr long kIterations = 4'000'000;
  const auto a = hn::Set(d, 0.999999), b = hn::Set(d, 1e-7);
  double best = 0.0, sink = 0.0;
  for (int rep = 0; rep < 5; ++rep) {
    hn::Vec<decltype(d)> acc[kChains];
    for (int k = 0; k < kChains; ++k) acc[k] = hn::Set(d, 1.0 + k);
    const auto t0 = std::chrono::steady_clock::now();
    for (long i = 0; i < kIterations; ++i)
      for (int k = 0; k < kChains; ++k) acc[k] = hn::MulAdd(acc[k], a, b);
    const double s = seconds(t0);
    for (int k = 0; k < kChains; ++k) sink += hn::GetLane(acc[k]);
    best = std::max(best, 2.0 * static_cast<double>(hn::Lanes(d)) * kChains * kIterations / s / 1e9);
  }
  // The chains' values, so that the loop is not removed (they stay finite: a < 1).
  return sink == sink ? best : 0.0;
}

// a[i] = b[i] + s c[i] over 3 arrays of 32 MiB each: 24 bytes moved per element (the stores'
// read for ownership not counted, as STREAM); the fastest of five repetitions.
double StreamGbps() {
  const hn::ScalableTag<double> d;
  const size_t n = (32u << 20) / sizeof(double), N = hn::Lanes(d);
  std::vector<double> a(n, 0.0), b(n, 1.0), c(n, 2.0);
  const auto s = hn::Set(d, 3.0);
  double best = 0.0;
  for (int rep = 0; rep < 5; ++rep) {
    const auto t0 = std::chrono::steady_clock::now();
    for (size_t i = 0; i + N <= n; i += N)
      hn::StoreU(hn::MulAdd(hn::LoadU(d, c.data() + i), s, hn::LoadU(d, b.data() + i)), d, a.data() + i);
    best = std::max(best, 24.0 * static_cast<double>(n) / seconds(t0) / 1e9);
  }
  return a[n / 2] == 7.0 ? best : 0.0;
}

const char* TargetName() { return hwy::TargetName(HWY_TARGET); }

}  // namespace crackle::cli::HWY_NAMESPACE
HWY_AFTER_NAMESPACE();

#if HWY_ONCE
namespace crackle::cli {

HWY_EXPORT(PeakGflops);
HWY_EXPORT(StreamGbps);
HWY_EXPORT(TargetName);

Ceilings measureCeilings() {
  return {HWY_DYNAMIC_DISPATCH(PeakGflops)(), HWY_DYNAMIC_DISPATCH(StreamGbps)(), HWY_DYNAMIC_DISPATCH(TargetName)()};
}

}  // namespace crackle::cli
#endif
