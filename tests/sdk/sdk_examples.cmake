# See CMakeLists.txt. -DBUILD_DIR -DSOURCE_DIR -DWORK -DCXX -DGENERATOR -DPYTHON
function(run)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "failed (${rc}): ${ARGN}\n${out}\n${err}")
  endif()
  set(run_out "${out}${err}" PARENT_SCOPE)
endfunction()

file(REMOVE_RECURSE ${WORK})
set(prefix ${WORK}/prefix)
run(${CMAKE_COMMAND} --install ${BUILD_DIR} --prefix ${prefix})
foreach(path bin/crackle bin/crackle-law-test lib/libcrackle_core.so lib/crackle/libcrackle_fracture.so
        include/crackle/sdk/cohesive_mode_I.hpp lib/cmake/crackle/crackleConfig.cmake lib/cmake/crackle/CracklePlugin.cmake)
  if(NOT EXISTS ${prefix}/${path})
    message(FATAL_ERROR "the install has no ${path}")
  endif()
endforeach()
set(crackle ${prefix}/bin/crackle)

# Each example copied out of the tree, as a user's folder, and built there; the crack law as
# sdk/README.md says, with no build type: crackle_add_plugin then builds it with Release's flags.
foreach(example linear_softening b_positive first_break)
  file(COPY ${SOURCE_DIR}/sdk/examples/${example} DESTINATION ${WORK})
  set(build_type -DCMAKE_BUILD_TYPE=Release)
  if(example STREQUAL "linear_softening")
    set(build_type "")
  endif()
  run(${CMAKE_COMMAND} -S ${WORK}/${example} -B ${WORK}/${example}/build -G ${GENERATOR}
      ${build_type} -DCMAKE_CXX_COMPILER=${CXX} -DCMAKE_PREFIX_PATH=${prefix})
  if(example STREQUAL "linear_softening" AND NOT run_out MATCHES "no CMAKE_BUILD_TYPE given, built with Release's flags")
    message(FATAL_ERROR "crackle_add_plugin did not default to Release's flags:\n${run_out}")
  endif()
  run(${CMAKE_COMMAND} --build ${WORK}/${example}/build)
endforeach()

# The crack law's own check (crackle_add_law_test in its CMakeLists.txt): the installed
# crackle-law-test runs its law_test.yaml.
run(${CMAKE_CTEST_COMMAND} --test-dir ${WORK}/linear_softening/build --output-on-failure)
if(NOT run_out MATCHES "law_linear_softening [.]+ +Passed")
  message(FATAL_ERROR "the out-of-tree law test did not run and pass:\n${run_out}")
endif()

# The crack law, found through the scene's plugins.paths; no plugin path from the environment.
set(ENV{CRACKLE_PLUGIN_PATH} "")
run(${crackle} run ${WORK}/linear_softening/scene.yaml --out ${WORK}/linear_softening/out)
if(run_out MATCHES "without optimisation")
  message(FATAL_ERROR "the crack law built with no build type was not optimised:\n${run_out}")
endif()
run(${PYTHON} ${SOURCE_DIR}/tests/sdk/check_linear_softening.py ${WORK}/linear_softening/out/results.h5 3e6 5)
message(STATUS "${run_out}")

# The monitor, beside the tree's crack law and detector.
run(${crackle} run ${WORK}/first_break/scene.yaml --out ${WORK}/first_break/out)
run(${PYTHON} ${SOURCE_DIR}/tests/sdk/check_first_break.py ${WORK}/first_break/out)
message(STATUS "${run_out}")

# The post-processor, found through CRACKLE_PLUGIN_PATH, swapped into a pipeline by name.
set(ENV{CRACKLE_PLUGIN_PATH} ${WORK}/b_positive/build)
run(${crackle} post --catalog ${WORK}/b_positive/catalog.csv --pipeline ${WORK}/b_positive/pipeline.yaml
    --out ${WORK}/b_positive/out)
file(READ ${WORK}/b_positive/out/summary.json summary)
string(JSON b GET "${summary}" post b_plus b_positive)
string(JSON n GET "${summary}" post b_plus differences)
# 20 positive differences of mean 0.5 above dM_c = 0.2: b+ = log10(e) / 0.3.
if(NOT n EQUAL 20 OR b LESS 1.44764 OR b GREATER 1.44766)
  message(FATAL_ERROR "post.b_plus: b_positive = ${b} from ${n} differences; expected 1.447648 from 20")
endif()
message(STATUS "b_positive = ${b} from ${n} differences (closed form 1.447648)")
