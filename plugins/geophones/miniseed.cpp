#include "miniseed.hpp"

#include <libmseed.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <stdexcept>

namespace crackle::geophones {

namespace {
void toFile(char* record, int length, void* file) {
  std::fwrite(record, 1, static_cast<std::size_t>(length), static_cast<std::FILE*>(file));
}

void copyCode(char* to, const std::string& code, std::size_t most, const char* what) {
  if (code.size() > most)
    throw std::runtime_error(std::string("miniSEED ") + what + " code '" + code + "' is longer than " +
                             std::to_string(most) + " characters");
  std::strncpy(to, code.c_str(), 10);
}
}  // namespace

char bandCode(double rate) {
  if (rate > 5000.0) return 'J';
  if (rate >= 1000.0) return 'G';
  if (rate >= 250.0) return 'D';
  if (rate >= 80.0) return 'H';
  return 'B';
}

void writeMiniSeed(const std::string& path, const Trace& t) {
  MSTrace* mst = mst_init(nullptr);
  if (!mst) throw std::runtime_error(path + ": libmseed cannot allocate a trace");
  try {
    copyCode(mst->network, t.network, 2, "network");
    copyCode(mst->station, t.station, 5, "station");
    copyCode(mst->location, t.location, 2, "location");
    copyCode(mst->channel, t.channel, 3, "channel");
  } catch (...) {
    mst_free(&mst);
    throw;
  }
  mst->dataquality = 'D';
  // hptime is in microseconds (HPTMODULUS): the start is rounded to one.
  mst->starttime = static_cast<hptime_t>(std::llround(t.start_time * HPTMODULUS));
  mst->samprate = t.sample_rate;
  mst->sampletype = 'd';
  mst->numsamples = static_cast<int64_t>(t.samples.size());
  mst->samplecnt = mst->numsamples;
  // libmseed frees datasamples with the trace: give it its own copy.
  const std::size_t bytes = t.samples.size() * sizeof(double);
  mst->datasamples = std::malloc(bytes > 0 ? bytes : 1);
  if (bytes > 0) std::memcpy(mst->datasamples, t.samples.data(), bytes);
  if (!t.samples.empty())
    mst->endtime =
        mst->starttime +
        static_cast<hptime_t>(std::llround((static_cast<double>(t.samples.size()) - 1.0) / t.sample_rate * HPTMODULUS));
  std::FILE* f = std::fopen(path.c_str(), "wb");
  if (!f) {
    mst_free(&mst);
    throw std::runtime_error(path + ": cannot write");
  }
  // SEED's fixed header keeps time to 100 us; blockette 1001 carries the microseconds, which
  // libmseed fills in each record when the template has one.
  MSRecord* tmpl = msr_init(nullptr);
  blkt_1001_s b1001{};
  msr_addblockette(tmpl, reinterpret_cast<char*>(&b1001), sizeof b1001, 1001, 0);
  std::memcpy(tmpl->network, mst->network, sizeof tmpl->network);  // the template's codes are the records'
  std::memcpy(tmpl->station, mst->station, sizeof tmpl->station);
  std::memcpy(tmpl->location, mst->location, sizeof tmpl->location);
  std::memcpy(tmpl->channel, mst->channel, sizeof tmpl->channel);
  tmpl->dataquality = mst->dataquality;
  int64_t packed = 0;
  const int records = mst_pack(mst, toFile, f, 4096, DE_FLOAT64, 1, &packed, 1, 0, tmpl);
  msr_free(&tmpl);
  const bool written = std::fclose(f) == 0;
  mst_free(&mst);
  if (records < 0 || packed != static_cast<int64_t>(t.samples.size()))
    throw std::runtime_error(path + ": libmseed packed " + std::to_string(packed) + " of " +
                             std::to_string(t.samples.size()) + " samples");
  if (!written) throw std::runtime_error(path + ": write failed");
}

}  // namespace crackle::geophones
