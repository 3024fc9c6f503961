# One scene across MPI ranks (docs/mpi.md): the same events, fields and summary as the serial run,
# bit for bit, on 2 and 3 ranks (oversubscribed on a 2-core machine), and what does not run split
# refused at its block.
set(expect ${PROJECT_SOURCE_DIR}/tests/kernel/expect_exit.cmake)
set(crackle_exe $<TARGET_FILE:crackle>)
# In any build: check --ranks refuses what does not run split, at its block.
add_test(NAME mpi_check_ranks_refuses_wet_opened_at_its_key COMMAND ${CMAKE_COMMAND} -DCODE=2
  "-DREGEX=kgd_viscosity.yaml:40:[0-9]+: error: 'fluid' \\(fracture_flow\\): wet: opened does not run across MPI ranks yet"
  "-DCOMMAND=${crackle_exe};check;${PROJECT_SOURCE_DIR}/configs/verification/kgd_viscosity.yaml;--ranks;2"
  -P ${expect})

if(NOT CRACKLE_MPI)  # the rest needs mpirun and the MPI build
  return()
endif()
find_program(MPIRUN NAMES mpirun REQUIRED)
set(mpi_env OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 OMPI_MCA_rmaps_base_oversubscribe=1)
set(same ${CMAKE_CURRENT_SOURCE_DIR}/same_as_serial.py)
# FDEM through its failure: crack elements that two ranks compute break (a border through a
# breaking crack), events.csv and every output field the serial run's.
# 3m: the same on 3 ranks split by METIS; 2t2: on 2 ranks of 2 OpenMP threads each.
add_test(NAME mpi_brazilian_disc_same_as_serial_on_2_and_3_ranks COMMAND /usr/bin/python3 ${same} ${crackle_exe}
  ${PROJECT_SOURCE_DIR}/configs/verification/brazilian_disc.yaml ${PROJECT_BINARY_DIR}/tests/mpi_brazilian 2 3 3m 2t2
  --border --set output.enabled=true --set output.every=0.2ms)
# Plain FEM (nodes shared by triangles of two ranks), in-situ stress with an excavation,
# absorbing boundaries and damping.
add_test(NAME mpi_kirsch_plain_fem_same_as_serial_on_2_and_3_ranks COMMAND /usr/bin/python3 ${same} ${crackle_exe}
  ${PROJECT_SOURCE_DIR}/configs/verification/kirsch.yaml ${PROJECT_BINARY_DIR}/tests/mpi_kirsch 2 3)
# Geophones (acceleration) along a strip: each receiver sampled by its triangle's owner; the
# series in results.h5 and the miniSEED traces the serial run's.
add_test(NAME mpi_geophones_same_as_serial_on_2_and_3_ranks COMMAND /usr/bin/python3 ${same} ${crackle_exe}
  ${PROJECT_SOURCE_DIR}/tests/geophones/scenes/strip_geophones.yaml ${PROJECT_BINARY_DIR}/tests/mpi_geophones 2 3
  --set output.enabled=true --set output.every=0.1ms)
# The P wave's speed (wave_speed_probe: a mean over each probe line's nodes, summed over the
# ranks): the motion bit for bit, the measured speed to 1e-9.
add_test(NAME mpi_p_wave_same_as_serial_on_2_ranks COMMAND /usr/bin/python3 ${same} ${crackle_exe}
  ${PROJECT_SOURCE_DIR}/configs/verification/p_wave.yaml ${PROJECT_BINARY_DIR}/tests/mpi_p_wave 2
  --verification-rel 1e-9 --set output.enabled=true)
# A bar broken across a weak bedding plane (two crack laws, fracture_energy_probe: the dissipated
# work summed over each element's owner): the motion and events bit for bit, G_I to 1e-9.
add_test(NAME mpi_bedding_tension_same_as_serial_on_3_ranks COMMAND /usr/bin/python3 ${same} ${crackle_exe}
  ${PROJECT_SOURCE_DIR}/configs/verification/fracture_bedding_tension.yaml ${PROJECT_BINARY_DIR}/tests/mpi_bedding 3
  --verification-rel 1e-9)
# Contact (the whole model's, on every rank alike): the disc's fragments pressing on one another,
# active pairs whose two sides are on two ranks (a border through a contact between fragments).
add_test(NAME mpi_brazilian_disc_with_contact_same_as_serial_on_2_and_3_ranks COMMAND /usr/bin/python3 ${same}
  ${crackle_exe} ${PROJECT_SOURCE_DIR}/configs/verification/brazilian_disc.yaml ${PROJECT_BINARY_DIR}/tests/mpi_brazilian_contact
  2 3 3m --border --contact-border --set "contact={type: penalty_contact}" --set output.enabled=true --set output.every=0.2ms)
# Blocks settling under gravity on a floor and on one another: contact and nothing that breaks.
add_test(NAME mpi_gravity_settling_contact_same_as_serial_on_2_and_3_ranks COMMAND /usr/bin/python3 ${same} ${crackle_exe}
  ${PROJECT_SOURCE_DIR}/tests/stability/scenes/gravity_settling.yaml ${PROJECT_BINARY_DIR}/tests/mpi_settling 2 3
  --contact-border --set output.enabled=true)
# Hydraulic fracturing with the lumped driver (`injection`, the whole model's cavity on every rank
# alike) and contact: a hole's breakdown, wet elements owned by two ranks (a border through the
# wet fracture); the summary's fluid block and fluid_pressure.csv exactly.
add_test(NAME mpi_hole_breakdown_injection_contact_same_as_serial_on_2_and_4_ranks COMMAND /usr/bin/python3 ${same}
  ${crackle_exe} ${PROJECT_SOURCE_DIR}/tests/fluid/scenes/hole_breakdown.yaml ${PROJECT_BINARY_DIR}/tests/mpi_hole_breakdown
  2 4 3m --wet-border --set "contact={type: penalty_contact}" --set output.enabled=true --set output.every=0.2ms)
# fracture_flow (the whole model's network on every rank alike): a well's two clusters pumped past
# breakdown with contact, the events' cluster column among what is compared; the wet network on
# two ranks or more. And the KGD fracture in the viscous regime (wet: broken), the crack along a
# border of the split: its wet elements, all broken, computed on two ranks; fluid_profile.csv exactly.
add_test(NAME mpi_stage_two_clusters_fracture_flow_contact_same_as_serial_on_2_and_3_ranks COMMAND /usr/bin/python3
  ${same} ${crackle_exe} ${PROJECT_SOURCE_DIR}/tests/stage/scenes/two_clusters_breakdown.yaml
  ${PROJECT_BINARY_DIR}/tests/mpi_two_clusters 2 3 3m --wet-border --set output.enabled=true --set output.every=5ms)
add_test(NAME mpi_kgd_fracture_flow_same_as_serial_on_2_and_3_ranks COMMAND /usr/bin/python3 ${same} ${crackle_exe}
  ${PROJECT_SOURCE_DIR}/configs/verification/kgd_viscosity.yaml ${PROJECT_BINARY_DIR}/tests/mpi_kgd 2 3
  --border --set fluid.wet=broken)
# A checkpoint of fracture_flow on 2 ranks (its cells renumbered from the wet list, the clusters
# written back into each part) restarts bit for bit.
add_test(NAME mpi_fracture_flow_checkpoint_on_2_ranks_restarts_bit_for_bit COMMAND /usr/bin/python3
  ${CMAKE_CURRENT_SOURCE_DIR}/restart_on_ranks.py ${crackle_exe} ${PROJECT_SOURCE_DIR}/tests/stage/scenes/two_clusters_breakdown.yaml
  ${PROJECT_BINARY_DIR}/tests/mpi_restart_flow 2 11000 --no-sigterm --set output.enabled=true --set output.every=5ms)
set_tests_properties(mpi_brazilian_disc_with_contact_same_as_serial_on_2_and_3_ranks
  mpi_gravity_settling_contact_same_as_serial_on_2_and_3_ranks
  mpi_hole_breakdown_injection_contact_same_as_serial_on_2_and_4_ranks
  mpi_stage_two_clusters_fracture_flow_contact_same_as_serial_on_2_and_3_ranks
  mpi_kgd_fracture_flow_same_as_serial_on_2_and_3_ranks mpi_fracture_flow_checkpoint_on_2_ranks_restarts_bit_for_bit PROPERTIES ENVIRONMENT "${mpi_env}")
set_tests_properties(mpi_brazilian_disc_same_as_serial_on_2_and_3_ranks mpi_kirsch_plain_fem_same_as_serial_on_2_and_3_ranks
  mpi_geophones_same_as_serial_on_2_and_3_ranks mpi_p_wave_same_as_serial_on_2_ranks
  mpi_bedding_tension_same_as_serial_on_3_ranks PROPERTIES ENVIRONMENT "${mpi_env}")
# What does not run across ranks yet is refused at its block, exit 2, by mpirun and by check --ranks.
add_test(NAME mpi_refuses_the_sneddon_probe_at_its_block COMMAND ${CMAKE_COMMAND} -DCODE=2
  "-DREGEX=sneddon.yaml:[0-9]+:[0-9]+: error: 'monitors\\[0\\]' \\(sneddon_probe\\) does not run across MPI ranks yet"
  "-DCOMMAND=${MPIRUN};-np;2;${crackle_exe};run;${PROJECT_SOURCE_DIR}/configs/verification/sneddon.yaml;--out;${PROJECT_BINARY_DIR}/tests/mpi_refused"
  -P ${expect})
set_tests_properties(mpi_refuses_the_sneddon_probe_at_its_block PROPERTIES ENVIRONMENT "${mpi_env}")
# A rank that fails alone (a triangle inverts in its part) ends every rank, exit 3, saying why.
add_test(NAME mpi_instability_on_one_rank_exits_3 COMMAND ${CMAKE_COMMAND} -DCODE=3
  "-DREGEX=numerically unstable: [0-9]+ triangle\\(s\\) inverted"
  "-DCOMMAND=${MPIRUN};-np;2;${crackle_exe};run;${PROJECT_SOURCE_DIR}/tests/stability/scenes/graded_borehole.yaml;--set;loads.0.pressure=100 GPa;--quiet;--out;${PROJECT_BINARY_DIR}/tests/mpi_unstable"
  -P ${expect})
set_tests_properties(mpi_instability_on_one_rank_exits_3 PROPERTIES ENVIRONMENT "${mpi_env}")
# A checkpoint written on 2 ranks restarts on 2 ranks bit for bit (the hole's breakdown with
# contact and the lumped fluid: their state each rank's copy, the broken elements gathered anew);
# on 3 it is refused.
add_test(NAME mpi_checkpoint_on_2_ranks_restarts_bit_for_bit COMMAND /usr/bin/python3
  ${CMAKE_CURRENT_SOURCE_DIR}/restart_on_ranks.py ${crackle_exe}
  ${PROJECT_SOURCE_DIR}/tests/fluid/scenes/hole_breakdown.yaml ${PROJECT_BINARY_DIR}/tests/mpi_restart 2 17000
  --long-end 5ms --set output.enabled=true --set output.every=0.2ms --set "contact={type: penalty_contact}")
set_tests_properties(mpi_checkpoint_on_2_ranks_restarts_bit_for_bit PROPERTIES ENVIRONMENT "${mpi_env}")
