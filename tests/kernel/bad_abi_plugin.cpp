// A plugin that claims another ABI: the loader must refuse it before registering anything.
#include "crackle/plugin_export.hpp"

CRACKLE_PLUGIN("bad_abi", "0.0.1")

void crackle_register(crackle::Registry&) {}
