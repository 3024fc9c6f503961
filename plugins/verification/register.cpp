#include "brazilian_strength_probe.hpp"
#include "crackle/plugin_export.hpp"
#include "fracture_energy_probe.hpp"
#include "kgd_probe.hpp"
#include "sneddon_probe.hpp"
#include "wave_speed_probe.hpp"

CRACKLE_PLUGIN("crackle_verification", "0.1.0")

void crackle_register(crackle::Registry& r) {
  r.add<crackle::verification::WaveSpeedProbe>();
  r.add<crackle::verification::BrazilianStrengthProbe>();
  r.add<crackle::verification::FractureEnergyProbe>();
  r.add<crackle::verification::SneddonProbe>();
  r.add<crackle::verification::KgdProbe>();
}
