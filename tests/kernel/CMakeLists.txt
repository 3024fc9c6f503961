crackle_add_test(test_kernel
  test_waves.cpp test_objectivity.cpp test_patch.cpp test_energy.cpp test_energy_balance.cpp test_in_situ.cpp
  test_time_step.cpp test_damped_step.cpp test_discretise.cpp test_plugins.cpp test_determinism.cpp test_fracture_sets.cpp
  test_thread_adapter.cpp test_partition.cpp)
add_dependencies(test_kernel crackle_fracture)
add_dependencies(test_kernel crackle_elastic crackle_loads crackle_seismicity)

# A plugin built for another ABI: loading it must be refused with both numbers named.
add_library(crackle_test_bad_abi MODULE bad_abi_plugin.cpp)
target_link_libraries(crackle_test_bad_abi PRIVATE crackle::core)
target_compile_definitions(crackle_test_bad_abi PRIVATE CRACKLE_PLUGIN_ABI=999)
set_target_properties(crackle_test_bad_abi PROPERTIES PREFIX "lib" CXX_VISIBILITY_PRESET hidden
  LIBRARY_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/tests/bad_abi_plugins)
add_dependencies(test_kernel crackle_test_bad_abi)
# A plugin that registers nothing, built without optimisation; one built with the standard
# library's debug mode (another container layout).
add_library(crackle_test_empty MODULE empty_plugin.cpp)
target_link_libraries(crackle_test_empty PRIVATE crackle::core)
target_compile_options(crackle_test_empty PRIVATE -O0)
add_library(crackle_test_debug_stl MODULE empty_plugin.cpp)
target_link_libraries(crackle_test_debug_stl PRIVATE crackle::core)
target_compile_definitions(crackle_test_debug_stl PRIVATE _GLIBCXX_DEBUG)
foreach(lib crackle_test_empty crackle_test_debug_stl)
  set_target_properties(${lib} PROPERTIES PREFIX "lib" CXX_VISIBILITY_PRESET hidden
    LIBRARY_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/tests/${lib})
  add_dependencies(test_kernel ${lib})
endforeach()

# Command-line refusals: exit status 2 and a message that names the place.
set(expect ${CMAKE_CURRENT_SOURCE_DIR}/expect_exit.cmake)
set(crackle_exe $<TARGET_FILE:crackle>)
set(scenes ${CMAKE_CURRENT_SOURCE_DIR}/scenes)
function(crackle_cli_test name code regex)
  add_test(NAME ${name} COMMAND ${CMAKE_COMMAND} -DCODE=${code} "-DREGEX=${regex}"
    "-DCOMMAND=${ARGN}" -P ${expect})
endfunction()
# The same with one environment variable (VAR=VALUE) for the command.
function(crackle_cli_test_env name code regex env)
  add_test(NAME ${name} COMMAND ${CMAKE_COMMAND} -DCODE=${code} "-DREGEX=${regex}" -DENV=${env}
    "-DCOMMAND=${ARGN}" -P ${expect})
endfunction()
crackle_cli_test(cli_misspelt_key 2 "bad_misspelt_key.yaml:[0-9]+:[0-9]+: error: .*did you mean 'density'"
  ${crackle_exe} check ${scenes}/bad_misspelt_key.yaml)
crackle_cli_test(cli_wrong_dimension 2 "bad_unit_dimension.yaml:[0-9]+:[0-9]+: error: 'materials.rock.E' expects a pressure"
  ${crackle_exe} check ${scenes}/bad_unit_dimension.yaml)
crackle_cli_test(cli_negative_modulus 2 "bad_negative_modulus.yaml:[0-9]+:[0-9]+: error: 'materials.rock.E' = -30 GPa .*out of range"
  ${crackle_exe} check ${scenes}/bad_negative_modulus.yaml)
crackle_cli_test(cli_poisson_half 2 "bad_poisson.yaml:[0-9]+:[0-9]+: error: .*'materials.rock.nu' = 0.5 is out of range"
  ${crackle_exe} check ${scenes}/bad_poisson.yaml)
crackle_cli_test(cli_unknown_type 2 "bad_unknown_type.yaml:[0-9]+:[0-9]+: error: unknown bulk_law type 'neo_hooken' \\(did you mean 'neo_hookean'\\?\\)"
  ${crackle_exe} check ${scenes}/bad_unknown_type.yaml)
crackle_cli_test(cli_step_above_limit 2 "bad_time_step.yaml:[0-9]+:[0-9]+: error: time step .* exceeds the stable limit"
  ${crackle_exe} check ${scenes}/bad_time_step.yaml)
crackle_cli_test(cli_bad_set 2 "did you mean 'density'"
  ${crackle_exe} check ${PROJECT_SOURCE_DIR}/configs/default.yaml --set materials.rock.densty=2000)
crackle_cli_test(cli_missing_scene 2 "no_such_scene.yaml: error: no such scene file"
  ${crackle_exe} check ${scenes}/no_such_scene.yaml)
add_test(NAME cli_other_abi COMMAND ${CMAKE_COMMAND} -DCODE=2
  "-DREGEX=libcrackle_test_bad_abi.so: error: plugin 'bad_abi' was built for plugin ABI 999.*has ABI [0-9]+"
  "-DCOMMAND=${crackle_exe};plugins" -DENV=CRACKLE_PLUGIN_PATH=${PROJECT_BINARY_DIR}/tests/bad_abi_plugins -P ${expect})
crackle_cli_test(cli_plugins_json 0 "\"name\": \"neo_hookean\"" ${crackle_exe} plugins --json)
# The SDK's rough edges: an empty registration is named, an unoptimised build warned
# about, a debug-mode standard library refused with the fix.
set(empty_dir ${PROJECT_BINARY_DIR}/tests/crackle_test_empty)
crackle_cli_test_env(cli_plugin_empty_registration_named 0
  "libcrackle_test_empty.so: warning: plugin 'empty' was built without optimisation.*CMAKE_BUILD_TYPE=Release.*libcrackle_test_empty.so: warning: loaded but registered no type: is its crackle_register empty"
  CRACKLE_PLUGIN_PATH=${empty_dir} ${crackle_exe} plugins)
crackle_cli_test_env(cli_unknown_type_names_empty_library 2
  "unknown bulk_law type 'neo_hooken' .*libcrackle_test_empty.so loaded but registered no type: is its crackle_register empty"
  CRACKLE_PLUGIN_PATH=${empty_dir} ${crackle_exe} check ${scenes}/bad_unknown_type.yaml)
crackle_cli_test_env(cli_plugin_debug_stl_refused 2
  "libcrackle_test_debug_stl.so: error: plugin 'empty' was built with (gcc|clang)-[0-9]+ libstdc[+][+]-cxx11abi1 debug-mode.*the plugin was built with -D_GLIBCXX_DEBUG.*rebuild the plugin without it"
  CRACKLE_PLUGIN_PATH=${PROJECT_BINARY_DIR}/tests/crackle_test_debug_stl ${crackle_exe} plugins)

# crackle plugins KIND lists that kind's types; an unknown name says the kinds and the folders searched.
add_test(NAME cli_plugins_by_kind COMMAND ${CMAKE_COMMAND} -DCODE=0
  "-DREGEX=mode_I_cohesive  \\[crack_law\\].*mixed_mode  \\[crack_law\\]" "-DABSENT=\\[bulk_law\\]|\\[load\\]"
  "-DCOMMAND=${crackle_exe};plugins;crack_law" -P ${expect})
crackle_cli_test(cli_plugins_unknown_names_folders 2
  "no plugin type or kind 'crak_law' \\(did you mean 'crack_law'\\?\\). kinds: .*bulk_law.*. plugin folders searched: [^ ]*lib/crackle"
  ${crackle_exe} plugins crak_law)

# Every committed scene checks, as a user runs it from the tree: configs/ and sdk/examples (whose
# plugins the tree builds too, CRACKLE_BUILD_SDK_EXAMPLES, into lib/crackle-examples, which the
# build tree's crackle loads by default). A scene is a YAML
# file with a top-level geometry block; the others there are sweeps (scene: ...) and post pipelines.
file(GLOB_RECURSE committed_yaml RELATIVE ${PROJECT_SOURCE_DIR} CONFIGURE_DEPENDS
  ${PROJECT_SOURCE_DIR}/configs/*.yaml ${PROJECT_SOURCE_DIR}/sdk/examples/*.yaml)
set(committed_scenes 0)
set(expected_scenes 20)  # in configs/; and the 2 of sdk/examples when built: a glob that stops finding them fails
if(CRACKLE_BUILD_SDK_EXAMPLES)
  set(expected_scenes 22)
endif()
foreach(yaml ${committed_yaml})
  file(STRINGS ${PROJECT_SOURCE_DIR}/${yaml} geometry REGEX "^geometry:")
  if(NOT geometry OR (yaml MATCHES "^sdk/" AND NOT CRACKLE_BUILD_SDK_EXAMPLES))
    continue()
  endif()
  string(REGEX REPLACE "[/.]" "_" name "${yaml}")
  crackle_cli_test(cli_check_${name} 0 "scene .*: ok.*stable time step" ${crackle_exe} check ${PROJECT_SOURCE_DIR}/${yaml})
  math(EXPR committed_scenes "${committed_scenes} + 1")
endforeach()
if(committed_scenes LESS expected_scenes)
  message(FATAL_ERROR "tests/kernel: ${committed_scenes} committed scenes found under configs/ and sdk/examples, "
                      "not the ${expected_scenes} known")
endif()
# A plugins.paths folder that is not there: named at its entry, with the build step when the
# scene's folder holds the plugin's CMakeLists.txt, where a type is then unknown; harmless when
# every type is found elsewhere.
add_test(NAME cli_missing_plugin_folder_is_named COMMAND ${CMAKE_COMMAND} -DCRACKLE=${crackle_exe}
  -DEXAMPLES=${PROJECT_SOURCE_DIR}/sdk/examples -DWORK=${PROJECT_BINARY_DIR}/tests/missing_plugin_folder
  -P ${CMAKE_CURRENT_SOURCE_DIR}/missing_plugin_folder.cmake)

# Every block is checked before the first step: what `run` would find only after the simulation
# (the post-processing pipeline, output fields) `check` finds too, and `run` refuses it before
# writing anything.
crackle_cli_test(cli_check_unknown_post_type 2
  "bad_post_type.yaml:12:[0-9]+: error: unknown post-processor type 'b_valeu' \\(did you mean 'b_value'\\?\\)"
  ${crackle_exe} check ${scenes}/bad_post_type.yaml)
crackle_cli_test(cli_check_bad_post_parameter 2
  "bad_post_parameter.yaml:12:[0-9]+: error: 'post.b.bin' = -0.1 is out of range"
  ${crackle_exe} check ${scenes}/bad_post_parameter.yaml)
crackle_cli_test(cli_check_unknown_output_field 2
  "bad_output_field.yaml:9:[0-9]+: error: output.fields: unknown field 'sigma_one'"
  ${crackle_exe} check ${scenes}/bad_output_field.yaml)
# Fields a process adds in its setup (the fluid driver's wet and fluid_pressure) are known.
crackle_cli_test(cli_check_fluid_fields 0 "ok"
  ${crackle_exe} check ${PROJECT_SOURCE_DIR}/configs/verification/kgd_toughness.yaml)
crackle_cli_test(cli_check_misspelt_fluid_field 2
  "error: output.fields: unknown field 'fluid_pressur' \\(did you mean 'fluid_pressure'\\?\\)"
  ${crackle_exe} check ${PROJECT_SOURCE_DIR}/configs/verification/kgd_toughness.yaml
  "--set=output.fields=[wet, fluid_pressur]")
foreach(case_regex
    "unknown_post_type|bad_post_type|bad_post_type.yaml:12:[0-9]+: error: unknown post-processor type 'b_valeu'"
    "bad_post_parameter|bad_post_parameter|bad_post_parameter.yaml:12:[0-9]+: error: 'post.b.bin' = -0.1 is out of range"
    "unknown_output_field|bad_output_field|bad_output_field.yaml:9:[0-9]+: error: output.fields: unknown field 'sigma_one'")
  string(REPLACE "|" ";" parts "${case_regex}")
  list(GET parts 0 case)
  list(GET parts 1 scene)
  list(GET parts 2 regex)
  add_test(NAME cli_run_${case} COMMAND ${CMAKE_COMMAND} -DCRACKLE=${crackle_exe} -DSCENE=${scenes}/${scene}.yaml
    -DOUT=${PROJECT_BINARY_DIR}/tests/run_refused/${case} "-DREGEX=${regex}"
    -P ${CMAKE_CURRENT_SOURCE_DIR}/run_refused.cmake)
endforeach()

# The output folder: written aside, replaced wholly, never mixed; a write error is exit 1.
crackle_add_test(test_output_folder test_output_folder.cpp)
add_test(NAME cli_output_folder COMMAND ${CMAKE_COMMAND} -DCRACKLE=${crackle_exe} -DSCENES=${scenes}
  -DWORK=${PROJECT_BINARY_DIR}/tests/output_folder_cli -P ${CMAKE_CURRENT_SOURCE_DIR}/output_folder.cmake)
add_test(NAME cli_output_full_disk COMMAND ${CMAKE_COMMAND} -DCRACKLE=${crackle_exe} -DSCENES=${scenes}
  -DWORK=${PROJECT_BINARY_DIR}/tests/output_full_disk -P ${CMAKE_CURRENT_SOURCE_DIR}/full_disk.cmake)
set_tests_properties(cli_output_full_disk PROPERTIES SKIP_REGULAR_EXPRESSION "SKIPPED:")

# Its own executable: it replaces the global operator new to count allocations.
crackle_add_test(test_no_allocation test_no_allocation.cpp)
add_dependencies(test_no_allocation crackle_elastic crackle_loads crackle_fracture)

# A run is reproducible on any core count, and when it changes its count as it goes: identical
# events.csv for 1 and 2 threads and for a run that switches between them.
add_test(NAME cli_events_same_on_1_2_and_switching_threads COMMAND ${CMAKE_COMMAND} -DCRACKLE=${crackle_exe}
  -DSCENE=${PROJECT_SOURCE_DIR}/configs/verification/pull_apart.yaml -DOUT=${PROJECT_BINARY_DIR}/tests/events_threads
  -P ${CMAKE_CURRENT_SOURCE_DIR}/same_events.cmake)

# The bench's JSON carries every case's fields, and absent stages cost zero.
# The catalogue's memory bound is measured without sanitizers (ASan's quarantine keeps freed rows).
if(CRACKLE_SANITIZE)
  set(bench_memory OFF)
else()
  set(bench_memory ON)
endif()
add_test(NAME cli_bench_fields COMMAND ${CMAKE_COMMAND} -DCRACKLE=${crackle_exe} -DMEMORY_BOUND=${bench_memory}
  -P ${CMAKE_CURRENT_SOURCE_DIR}/bench_fields.cmake)

# Smaller input defects: each is an input error (exit 2) at its place.
crackle_cli_test(cli_duplicate_key_names_both_lines 2
  "bad_duplicate_key.yaml:6:72: error: duplicate key 'E' in materials.rock \\(first given at [^)]*bad_duplicate_key.yaml:6:29\\).*bad_duplicate_key.yaml:8:1: error: duplicate key 'time' \\(first given at [^)]*bad_duplicate_key.yaml:7:1\\)"
  ${crackle_exe} check ${scenes}/bad_duplicate_key.yaml)
crackle_cli_test(cli_duplicate_key_in_post_pipeline_file 2
  "bad_duplicate_post.yaml:3:46: error: duplicate key 'bin_width' in post\\[0\\] \\(first given at [^)]*bad_duplicate_post.yaml:3:30\\)"
  ${crackle_exe} post --catalog ${PROJECT_SOURCE_DIR}/tests/seismicity/data/default_columns.csv
  --pipeline ${scenes}/bad_duplicate_post.yaml --out ${PROJECT_BINARY_DIR}/tests/cli_duplicate_post)
crackle_cli_test(cli_duplicate_key_in_sweep_file 2
  "bad_duplicate_sweep.yaml:6:1: error: duplicate key 'mode' \\(first given at [^)]*bad_duplicate_sweep.yaml:5:1\\)"
  ${crackle_exe} sweep ${scenes}/bad_duplicate_sweep.yaml --quiet --out ${PROJECT_BINARY_DIR}/tests/cli_duplicate_sweep)
crackle_cli_test(cli_set_value_error_names_the_option 2
  "--set time.end=-1ms: error: 'time.end' = -1ms \\(-0.001 s\\) is out of range: must be > 0 s"
  ${crackle_exe} check ${scenes}/small_elastic.yaml --set time.end=-1ms)
crackle_cli_test(cli_set_path_through_a_value 2
  "--set materials.rock.E.x=1: error: 'materials.rock.E.x': 'materials.rock.E' is the value '30 GPa', not a block"
  ${crackle_exe} check ${scenes}/small_elastic.yaml --set materials.rock.E.x=1)
crackle_cli_test(cli_set_word_as_list_index 2
  "--set loads.first.vx=1: error: 'loads.first.vx': 'loads' is a list: 'first' must be an index"
  ${crackle_exe} check ${scenes}/small_elastic.yaml --set loads.first.vx=1)
crackle_cli_test(cli_negative_thread_count 2
  "crackle run: error: --threads -3: the thread count must be 0 \\(all cores\\) to [0-9]+"
  ${crackle_exe} run ${scenes}/small_elastic.yaml --threads -3 --out ${PROJECT_BINARY_DIR}/tests/threads_refused)
crackle_cli_test(cli_absurd_thread_count 2 "crackle bench: error: --threads 1000000: the thread count must be"
  ${crackle_exe} bench --threads 1 --threads 1000000)
crackle_cli_test(cli_end_and_output_interval_must_be_positive 2
  "bad_time_range.yaml:8:8: error: 'time.end' = -1 ms \\(-0.001 s\\) is out of range: must be > 0 s.*bad_time_range.yaml:10:10: error: 'output.every' = 0 s is out of range: must be > 0 s"
  ${crackle_exe} check ${scenes}/bad_time_range.yaml)
crackle_cli_test(cli_zero_output_interval_by_set 2 "--set output.every=0: error: 'output.every' = 0 is out of range"
  ${crackle_exe} check ${scenes}/small_elastic.yaml --set output.every=0)
crackle_cli_test(cli_names_not_in_the_mesh_at_their_key 2
  "bad_mesh_names.yaml:9:18: error: cracks.region: no mesh region 'rok' \\(did you mean 'rock'\\?\\).*bad_mesh_names.yaml:12:15: error: cracks.interfaces\\[0\\]: no edge group in the mesh named 'lfet' \\(did you mean 'left'\\?\\)"
  ${crackle_exe} check ${scenes}/bad_mesh_names.yaml)
crackle_cli_test(cli_scene_is_a_directory 2 "scenes: error: is a directory, not a scene file"
  ${crackle_exe} check ${scenes})
foreach(case truncated corrupt unreadable)
  add_test(NAME cli_${case}_plugin_is_an_error COMMAND ${CMAKE_COMMAND} -DCRACKLE=${crackle_exe} -DCASE=${case}
    -DLIBRARY=$<TARGET_FILE:crackle_elastic> -DWORK=${PROJECT_BINARY_DIR}/tests/damaged_plugin_${case}
    -P ${CMAKE_CURRENT_SOURCE_DIR}/damaged_plugin.cmake)
  set_tests_properties(cli_${case}_plugin_is_an_error PROPERTIES SKIP_REGULAR_EXPRESSION "SKIPPED:")
endforeach()
set_tests_properties(cli_corrupt_plugin_is_an_error PROPERTIES LABELS hostile)

# Threads capped at the cores before the first step; OpenMP waits that do not stall on a busy core.
add_test(NAME cli_threads_capped_and_short_spin COMMAND ${CMAKE_COMMAND} -DCRACKLE=${crackle_exe}
  -DSCENE=${PROJECT_SOURCE_DIR}/configs/verification/pull_apart.yaml -DOUT=${PROJECT_BINARY_DIR}/tests/thread_choice
  -P ${CMAKE_CURRENT_SOURCE_DIR}/thread_choice.cmake)

# A library in a plugin folder that is no crackle plugin is refused from its symbol table,
# before dlopen would run its constructors.
enable_language(C)
add_library(not_a_plugin MODULE not_a_plugin.c)
set_target_properties(not_a_plugin PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/tests/not_a_plugin)
add_test(NAME cli_non_plugin_library_refused_unloaded COMMAND ${CMAKE_COMMAND} -E env
  CRACKLE_PLUGIN_PATH=${PROJECT_BINARY_DIR}/tests/not_a_plugin ${crackle_exe} plugins)
set_tests_properties(cli_non_plugin_library_refused_unloaded PROPERTIES LABELS hostile WILL_FAIL FALSE
  PASS_REGULAR_EXPRESSION "libnot_a_plugin.so: error: not a crackle plugin: .*it was not loaded, so none of its code ran"
  FAIL_REGULAR_EXPRESSION "constructor ran")
add_dependencies(test_kernel not_a_plugin)
