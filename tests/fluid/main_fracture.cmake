# Runs CRACKLE on SCENE with the overrides in SETS (a ;-list) into OUT, then checks the main
# fracture's direction with main_fracture.py.
set(args run ${SCENE} --out ${OUT} --quiet)
foreach(s ${SETS})
  list(APPEND args --set "${s}")
endforeach()
execute_process(COMMAND ${CRACKLE} ${args} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "crackle run failed (${rc}):\n${out}\n${err}")
endif()
execute_process(COMMAND /usr/bin/python3 ${SCRIPT} ${OUT}/events.csv ${MAX_DEGREES} ${MIN_ELEMENTS}
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
message(STATUS "${out}${err}")
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "${out}${err}")
endif()
