#pragma once
// miniSEED (SEED 2.4 data records, libmseed 2.x) writing of uniformly sampled traces.
#include <string>
#include <vector>

namespace crackle::geophones {

struct Trace {
  std::string network, station, location, channel;  // SEED codes (2, 5, 2, 3 characters at most)
  double start_time = 0.0;                          // seconds since 1970-01-01 UTC
  double sample_rate = 0.0;                         // Hz
  std::vector<double> samples;                      // float64 (encoding 5), big-endian
};

// Writes `trace` into `path` (replaced) as 4096-byte records; throws std::runtime_error naming
// the file when libmseed refuses or the file cannot be written.
void writeMiniSeed(const std::string& path, const Trace& trace);

// The SEED band code of a sample rate (FDSN: J > 5000 Hz, G 1000-5000, D 250-1000, H 80-250, B below).
char bandCode(double sample_rate);

}  // namespace crackle::geophones
