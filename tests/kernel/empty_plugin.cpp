// A plugin whose crackle_register adds nothing (built without optimisation): the loader names it
// where a type is not found, and warns that it was built without optimisation.
#include "crackle/plugin_export.hpp"

CRACKLE_PLUGIN("empty", "0.0.1")

void crackle_register(crackle::Registry&) {}
