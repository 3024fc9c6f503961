# A horizontal-well stage (docs/multicluster.md): the split between perforation clusters
# through the kernel, against the perforation-friction balance, and each cluster's events. Each
# case is a small scene of two clusters (tests/stage/scenes/two_clusters.yaml), a few seconds.
set(check ${CMAKE_CURRENT_SOURCE_DIR}/check_stage.py)
set(two ${CMAKE_CURRENT_SOURCE_DIR}/scenes/two_clusters.yaml)
function(stage_case name)
  add_test(NAME stage_${name} COMMAND /usr/bin/python3 ${check} ${PROJECT_BINARY_DIR}/tests/stage/${name}
    --run $<TARGET_FILE:crackle> ${ARGN})
  set_tests_properties(stage_${name} PROPERTIES ENVIRONMENT "CRACKLE_PLUGIN_PATH=;OMP_NUM_THREADS=1" TIMEOUT 300)
endfunction()

# Two clusters placed symmetrically split evenly (the mesh is Gmsh's, not mirror-symmetric:
# 0.3 % apart), with the volume kept.
stage_case(two_symmetric_clusters_split_evenly ${two} --even 0.01 --balance 1e-3)
# Unequal perforations (4 against 16): every recorded rate is the balance solved by hand from
# the pressures written beside it, within 2 %.
stage_case(split_matches_perforation_balance_by_hand ${two}
  "--set=geometry.wells.0.clusters.1.perforations=4" --hand 0.02 --uneven 0.05 --balance 1e-3)
# Unequal notches (1.2 m against 0.4 m, a stiffer one): at a low friction the split follows the
# notches; with two 6 mm perforations each (a friction about 250 times higher) it tends to even.
stage_case(unequal_notches_split_unevenly_at_low_friction ${two}
  "--set=geometry.wells.0.clusters.1.length=0.4 m" --uneven 0.1 --hand 0.02)
stage_case(high_perforation_friction_evens_the_split ${two}
  "--set=geometry.wells.0.clusters.1.length=0.4 m"
  "--set=geometry.wells.0.clusters.0.perforations=2" "--set=geometry.wells.0.clusters.1.perforations=2"
  "--set=geometry.wells.0.clusters.0.diameter=6 mm" "--set=geometry.wells.0.clusters.1.diameter=6 mm"
  --even 0.05 --hand 0.02)
# Pumped past breakdown (scenes/two_clusters_breakdown.yaml): events carry their cluster, the
# post pipeline keeps each cluster's by the filter `cluster`, the stage's volume stays balanced,
# and a run stopped twice restarts bit for bit (the split's state travels in the checkpoint).
set(breakdown ${CMAKE_CURRENT_SOURCE_DIR}/scenes/two_clusters_breakdown.yaml)
stage_case(events_carry_their_cluster ${breakdown} --events --balance 1e-3
  --post $<TARGET_FILE:crackle> ${CMAKE_CURRENT_SOURCE_DIR}/scenes/per_cluster_post.yaml)
add_test(NAME stage_stopped_twice_restarts_bit_for_bit
  COMMAND /usr/bin/python3 ${PROJECT_SOURCE_DIR}/tests/restart/restart_check.py $<TARGET_FILE:crackle> ${breakdown}
          ${PROJECT_BINARY_DIR}/tests/stage/restart fracture_flow)
set_tests_properties(stage_stopped_twice_restarts_bit_for_bit PROPERTIES
  ENVIRONMENT "CRACKLE_PLUGIN_PATH=;OMP_NUM_THREADS=1" TIMEOUT 300)
# Stress shadow: three clusters 1 m apart, closer than the half-length their fractures reach;
# the middle one takes less fluid than each outer one and grows the shortest fracture (measured:
# shares 0.38, 0.24, 0.38; wet lengths 6.6, 2.0, 4.7 m).
stage_case(middle_of_three_close_clusters_is_shadowed ${CMAKE_CURRENT_SOURCE_DIR}/scenes/three_close_clusters.yaml
  --shadowed middle --balance 1e-3)
# Different in-situ stresses (scenes/two_clusters_stress_gradient.yaml: closure 22 MPa at the
# west cluster, 18 MPa at the east one, 16 m apart): the east one takes more, every recorded
# rate the balance by hand within 2 %; with two 6 mm perforations each the split tends to even
# (within 5 %).
set(gradient ${CMAKE_CURRENT_SOURCE_DIR}/scenes/two_clusters_stress_gradient.yaml)
stage_case(clusters_under_different_stresses_split_by_the_balance ${gradient} --uneven 0.05 --hand 0.02 --balance 1e-3)
stage_case(clusters_under_different_stresses_even_at_high_friction ${gradient}
  "--set=geometry.wells.0.clusters.0.perforations=2" "--set=geometry.wells.0.clusters.1.perforations=2"
  "--set=geometry.wells.0.clusters.0.diameter=6 mm" "--set=geometry.wells.0.clusters.1.diameter=6 mm"
  --even 0.05 --hand 0.02)
