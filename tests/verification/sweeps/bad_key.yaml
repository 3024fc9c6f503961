# A parameter that is no key of the scene: refused before anything runs long.
scene: ../../../configs/verification/p_wave.yaml
parameters:
  materials.rock.densty: [2700 kg/m^3]
