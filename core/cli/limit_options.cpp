// --max-steps, --max-memory and --max-disk (see limit_options.hpp).
#include "limit_options.hpp"

#include <boost/program_options.hpp>

namespace crackle::cli {

void LimitOptions::addTo(boost::program_options::options_description& opts, const std::string& what) {
  namespace po = boost::program_options;
  opts.add_options()("max-steps", po::value(&limits.max_steps),
                     ("refuse " + what + " of more steps than this (default 1e7)").c_str())(
      "max-memory", po::value(&max_memory),
      ("refuse " + what +
       " that would hold more memory than this (bytes, or with K, M, G, T; default half the machine's)")
          .c_str())("max-disk", po::value(&max_disk),
                    ("refuse " + what +
                     " that would write more than this (bytes, or with K, M, G, T; default the space free where it "
                     "writes)")
                        .c_str());
}

const SceneLimits& LimitOptions::parsed() {
  if (!max_memory.empty()) limits.max_memory_bytes = parseMemorySize(max_memory);
  if (!max_disk.empty()) limits.max_disk_bytes = parseMemorySize(max_disk, "--max-disk");
  return limits;
}

}  // namespace crackle::cli
