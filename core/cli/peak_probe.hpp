#pragma once
// The machine's ceilings for crackle bench's roofline: one core's peak rate of double-precision
// floating-point operations (independent fused multiply-adds at the widest vector the processor
// has) and its memory bandwidth (a STREAM triad on arrays far larger than the caches).
namespace crackle::cli {

struct Ceilings {
  double gflops = 0.0;       // 1e9 floating-point operations per second, one core
  double stream_gbps = 0.0;  // 1e9 bytes per second moved by a[i] = b[i] + s c[i], one core
  const char* target = "";   // the instruction set measured
};

// About half a second of measurement.
Ceilings measureCeilings();

}  // namespace crackle::cli
