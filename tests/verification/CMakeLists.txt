crackle_add_test(test_verification test_wave_probe.cpp)
foreach(plugin crackle_verification crackle_elastic crackle_loads)
  add_dependencies(test_verification ${plugin})
endforeach()

# crackle sweep from the command line: a two-variant sweep runs and writes two rows; bad sweep
# files exit 2 naming FILE:LINE:COLUMN.
set(crackle_exe $<TARGET_FILE:crackle>)
set(sweeps ${CMAKE_CURRENT_SOURCE_DIR}/sweeps)
add_test(NAME cli_sweep_two_variants COMMAND ${CMAKE_COMMAND} -DCRACKLE=${crackle_exe}
  -DSWEEP=${sweeps}/two_sizes.yaml -DOUT=${PROJECT_BINARY_DIR}/tests/sweep_two_sizes -DROWS=2
  -DPARAMS=geometry.mesh.size "-DCELLS=\n0,40 mm,ok,.*\n1,20 mm,ok,"
  -P ${CMAKE_CURRENT_SOURCE_DIR}/expect_sweep.cmake)
# A log range (40 mm x (20/40)^(k/2): 40, 28.2843, 20 mm) zipped with a list of safety factors.
add_test(NAME cli_sweep_log_range_zip COMMAND ${CMAKE_COMMAND} -DCRACKLE=${crackle_exe}
  -DSWEEP=${sweeps}/log_range_zip.yaml -DOUT=${PROJECT_BINARY_DIR}/tests/sweep_log_range_zip -DROWS=3
  "-DPARAMS=geometry.mesh.size,time.safety"
  "-DCELLS=\n0,40 mm,0.5,ok,.*\n1,28.2843 mm,0.4,ok,.*\n2,20 mm,0.3,ok,"
  -P ${CMAKE_CURRENT_SOURCE_DIR}/expect_sweep.cmake)
# The batch sweep: a Slurm job array run task by task as Slurm would, --collect equal to the
# local sweep but for the wall time, --emit list, a missing and a failed variant named.
add_test(NAME cli_sweep_emit_slurm_then_collect_equals_local COMMAND /usr/bin/python3
  ${CMAKE_CURRENT_SOURCE_DIR}/sweep_batch.py ${crackle_exe} ${sweeps} ${PROJECT_BINARY_DIR}/tests/sweep_batch)
# The same job array submitted for real: sbatch to a one-node Slurm the test starts (its own
# munged, slurmctld and slurmd, files and ports), --collect equal to the local sweep. Skipped
# (exit 77) without slurm-wlm and munge, or not as root. Its daemons clash with nothing (ports
# chosen free, all else in its folder), so it runs beside other tests.
add_test(NAME sweep_slurm_job_array_on_a_real_slurm COMMAND /usr/bin/python3
  ${CMAKE_CURRENT_SOURCE_DIR}/slurm_real.py ${crackle_exe} ${sweeps} ${PROJECT_BINARY_DIR}/tests/slurm_real)
set_tests_properties(sweep_slurm_job_array_on_a_real_slurm PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 240)
set(expect ${PROJECT_SOURCE_DIR}/tests/kernel/expect_exit.cmake)
function(crackle_sweep_refusal name regex sweep)
  add_test(NAME ${name} COMMAND ${CMAKE_COMMAND} -DCODE=2 "-DREGEX=${regex}"
    "-DCOMMAND=${crackle_exe};sweep;${sweeps}/${sweep};--quiet;--out;${PROJECT_BINARY_DIR}/tests/${name}" -P ${expect})
endfunction()
crackle_sweep_refusal(cli_sweep_misspelt_range
  "bad_range.yaml:7:[0-9]+: error: unknown key 'cout' in the range of 'time.safety' \\(did you mean 'count'\\?\\)"
  bad_range.yaml)
crackle_sweep_refusal(cli_sweep_zip_lengths
  "bad_zip.yaml:6:[0-9]+: error: mode zip: 'time.safety' has 3 values, 'geometry.mesh.size' has 2" bad_zip.yaml)
crackle_sweep_refusal(cli_sweep_bad_scene_key
  "bad_key.yaml:4:[0-9]+: error: variant 0 .*not a valid scene.*--set materials.rock.densty=2700 kg/m\\^3: error: .*did you mean 'density'"
  bad_key.yaml)
add_test(NAME cli_sweep_failed_variant COMMAND ${CMAKE_COMMAND} -DCODE=1
  "-DREGEX=variant_1 .*failed: wave_speed_probe: no velocity peak at x = 1.2 m.*wrote .*sweep.csv \\(2 variants\\)"
  "-DCOMMAND=${crackle_exe};sweep;${sweeps}/short_run.yaml;--out;${PROJECT_BINARY_DIR}/tests/cli_sweep_failed_variant"
  -P ${expect})
