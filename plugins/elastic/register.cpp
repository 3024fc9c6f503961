#include "crackle/plugin_export.hpp"
#include "neo_hookean.hpp"

CRACKLE_PLUGIN("crackle_elastic", "0.1.0")

void crackle_register(crackle::Registry& r) { r.add<crackle::elastic::NeoHookean>(); }
