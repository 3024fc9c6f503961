#pragma once
// Loads the seismicity plugin from the build tree once per test process.
#include <string>

#include "crackle/plugin.hpp"

namespace crackle::test {

inline void loadSeismicityPlugin() {
  if (Registry::instance().find("post_processor", "b_value")) return;
  PluginLoader(Registry::instance())
      .loadLibrary(std::string(CRACKLE_BINARY_DIR) + "/lib/crackle/libcrackle_seismicity.so");
}

}  // namespace crackle::test
