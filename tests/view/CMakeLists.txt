# Looking at a run: ParaView 5.11 as the client of the results files (its three XDMF readers),
# and `crackle view`'s snapshots.
set(bar_split ${CMAKE_CURRENT_SOURCE_DIR}/scenes/bar_split.yaml)
add_test(NAME paraview_three_readers_see_every_block_array_and_time
  COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/run_paraview_check.py $<TARGET_FILE:crackle>
          ${bar_split} ${PROJECT_BINARY_DIR}/tests/view/paraview)
set_tests_properties(paraview_three_readers_see_every_block_array_and_time PROPERTIES
  ENVIRONMENT "CRACKLE_PLUGIN_PATH=;OMP_NUM_THREADS=1" TIMEOUT 300)
add_test(NAME view_snapshot_draws_broken_elements_where_the_crack_is
  COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/check_view.py $<TARGET_FILE:crackle>
          ${bar_split} ${PROJECT_BINARY_DIR}/tests/view/snapshot)
set_tests_properties(view_snapshot_draws_broken_elements_where_the_crack_is PROPERTIES
  ENVIRONMENT "CRACKLE_PLUGIN_PATH=;OMP_NUM_THREADS=1" TIMEOUT 300)
add_test(NAME view_refuses_what_it_cannot_draw
  COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/check_view_refusals.py $<TARGET_FILE:crackle>
          ${bar_split} ${PROJECT_BINARY_DIR}/tests/view/refusals)
set_tests_properties(view_refuses_what_it_cannot_draw PROPERTIES
  ENVIRONMENT "CRACKLE_PLUGIN_PATH=;OMP_NUM_THREADS=1" TIMEOUT 300 LABELS hostile)
add_test(NAME fracture_map_draws_breaks_by_mode_traces_thin_and_a_clipped_scale
  COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/check_fracture_map.py $<TARGET_FILE:crackle>
          ${bar_split} ${PROJECT_BINARY_DIR}/tests/view/fracture_map)
set_tests_properties(fracture_map_draws_breaks_by_mode_traces_thin_and_a_clipped_scale PROPERTIES
  ENVIRONMENT "CRACKLE_PLUGIN_PATH=;OMP_NUM_THREADS=1" TIMEOUT 300)
