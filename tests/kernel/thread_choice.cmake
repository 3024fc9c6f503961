# A run's threads and OpenMP waits: OMP_NUM_THREADS beyond the cores is capped before the first
# step (with a note in the summary), and without a wait policy in the environment crackle runs
# with its short spin count; a policy the user set is kept.
cmake_host_system_information(RESULT cores QUERY NUMBER_OF_LOGICAL_CORES)
function(run_with out)
  execute_process(COMMAND ${CMAKE_COMMAND} -E env --unset=GOMP_SPINCOUNT --unset=OMP_WAIT_POLICY ${ARGN}
                  ${CRACKLE} run ${SCENE} --out ${OUT}/${out} --quiet RESULT_VARIABLE rc ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "crackle run (${ARGN}) failed (${rc}): ${err}")
  endif()
  file(READ ${OUT}/${out}/summary.json summary)
  set(summary "${summary}" PARENT_SCOPE)
endfunction()

run_with(capped OMP_NUM_THREADS=100000)
string(JSON threads GET "${summary}" threads)
string(JSON note GET "${summary}" threads_note)
if(threads GREATER cores OR NOT note MATCHES "100000 threads asked for \\(OMP_NUM_THREADS\\), ${cores} cores")
  message(FATAL_ERROR "OMP_NUM_THREADS=100000 on ${cores} cores: ${threads} threads, note '${note}'")
endif()
string(JSON wait GET "${summary}" openmp_wait)
if(NOT wait STREQUAL "GOMP_SPINCOUNT=1000")
  message(FATAL_ERROR "no wait policy in the environment: the run waited with '${wait}', not GOMP_SPINCOUNT=1000")
endif()

run_with(policy OMP_NUM_THREADS=1 OMP_WAIT_POLICY=active)
string(JSON wait GET "${summary}" openmp_wait)
if(NOT wait STREQUAL "OMP_WAIT_POLICY=active")
  message(FATAL_ERROR "OMP_WAIT_POLICY=active was replaced: '${wait}'")
endif()
message(STATUS "ok: ${threads} threads of 100000 asked on ${cores} cores; waits as set")
