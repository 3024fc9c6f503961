// The plugin library's entry points.
#include "crackle/plugin_export.hpp"
#include "penalty_contact.hpp"

CRACKLE_PLUGIN("crackle_contact", "0.1.0")

void crackle_register(crackle::Registry& r) { r.add<crackle::contact::PenaltyContact>(); }
