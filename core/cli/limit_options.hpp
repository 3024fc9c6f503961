#pragma once
// --max-steps, --max-memory and --max-disk: the limits check, run and sweep refuse a scene beyond.
#include <boost/program_options/options_description.hpp>
#include <string>

#include "crackle/scene.hpp"

namespace crackle::cli {

struct LimitOptions {
  SceneLimits limits;
  std::string max_memory, max_disk;
  // `what`: "a run", "a variant".
  void addTo(boost::program_options::options_description& opts, const std::string& what);
  // The limits, the sizes parsed (an InputError at the option when one is no size).
  const SceneLimits& parsed();
};

}  // namespace crackle::cli
