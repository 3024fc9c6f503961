# A stopped run's folder damaged as a hostile user would, then --restart: exit 2
# naming the file and what is wrong, the folder left as it was (label hostile).
crackle_add_test(test_hostile_checkpoint test_state_files.cpp)
target_link_libraries(test_hostile_checkpoint PRIVATE HDF5::HDF5)
set_tests_properties(test_hostile_checkpoint PROPERTIES LABELS hostile)

set(scene ${PROJECT_SOURCE_DIR}/tests/fluid/scenes/hole_breakdown.yaml)
function(hostile_checkpoint_test name case)
  add_test(NAME ${name} COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/hostile_checkpoint.py
           $<TARGET_FILE:crackle> ${scene} ${PROJECT_BINARY_DIR}/tests/hostile_checkpoint/${case} ${case})
  set_tests_properties(${name} PROPERTIES LABELS hostile ENVIRONMENT "CRACKLE_PLUGIN_PATH=;OMP_NUM_THREADS=1"
                       TIMEOUT 300)
endfunction()
# The run stopped after its first events, once: every case damages a copy of it (a ctest fixture).
hostile_checkpoint_test(hostile_checkpoint_stopped_run_after_first_events stopped)
set_tests_properties(hostile_checkpoint_stopped_run_after_first_events PROPERTIES FIXTURES_SETUP hostile_stopped)
set(cases
  edited_displacement flipped_broken_flag removed_dataset documented_checksums_then_other_build
  events_csv_missing events_csv_cut_to_header events_csv_row_changed fluid_pressure_csv_missing
  checkpoint_empty checkpoint_random checkpoint_truncated checkpoint_of_another_program checkpoint_garbled_inside)
foreach(case ${cases})
  hostile_checkpoint_test(hostile_checkpoint_${case}_refused ${case})
  set_tests_properties(hostile_checkpoint_${case}_refused PROPERTIES FIXTURES_REQUIRED hostile_stopped)
endforeach()
