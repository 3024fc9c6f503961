# Checkpoint and restart through the command line: a run stopped (--stop-after-steps, SIGTERM,
# SIGINT) and restarted is bit for bit the run left alone (with either fluid driver); a restart
# with another scene is refused.
set(scene ${PROJECT_SOURCE_DIR}/tests/fluid/scenes/hole_breakdown.yaml)
function(restart_test name case)
  add_test(NAME ${name} COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/restart_check.py $<TARGET_FILE:crackle>
           ${scene} ${PROJECT_BINARY_DIR}/tests/restart/${case} ${case})
  set_tests_properties(${name} PROPERTIES ENVIRONMENT "CRACKLE_PLUGIN_PATH=;OMP_NUM_THREADS=1" TIMEOUT 900)
endfunction()
# The run left alone, once: the three bit-for-bit cases compare with it (a ctest fixture).
restart_test(restart_reference_run_breaks_and_injects reference)
set_tests_properties(restart_reference_run_breaks_and_injects PROPERTIES FIXTURES_SETUP restart_reference)
restart_test(restart_stopped_twice_at_steps_continues_bit_for_bit stop_after_steps)
restart_test(restart_after_sigterm_files_valid_and_bit_for_bit sigterm)
restart_test(restart_after_sigint_files_valid_and_bit_for_bit sigint)
restart_test(restart_with_another_scene_or_no_checkpoint_refused refusal)
set_tests_properties(restart_stopped_twice_at_steps_continues_bit_for_bit restart_after_sigterm_files_valid_and_bit_for_bit
  restart_after_sigint_files_valid_and_bit_for_bit PROPERTIES FIXTURES_REQUIRED restart_reference)
# The same scene with the fracture_flow driver: its network's state travels in the checkpoint.
restart_test(restart_fracture_flow_stopped_twice_continues_bit_for_bit fracture_flow)
# A verification monitor's verdict waits for the end of the restart: the stopped Brazilian disc
# (its strength probe) exits 143, and the restart's verification block is the run left alone's.
add_test(NAME restart_monitor_verdict_waits_for_the_restarts_end COMMAND /usr/bin/python3
  ${CMAKE_CURRENT_SOURCE_DIR}/monitor_after_restart.py $<TARGET_FILE:crackle>
  ${PROJECT_SOURCE_DIR}/configs/verification/brazilian_disc.yaml ${PROJECT_BINARY_DIR}/tests/restart/monitor 12000)
set_tests_properties(restart_monitor_verdict_waits_for_the_restarts_end PROPERTIES
  ENVIRONMENT "CRACKLE_PLUGIN_PATH=;OMP_NUM_THREADS=1" TIMEOUT 900)
