# `crackle run` of a scene with a mistake that only the post-processing or the output would meet:
# exit 2 naming FILE:LINE:COLUMN before the first step, and nothing written (no OUT, no OUT.partial).
#   -DCRACKLE=... -DSCENE=... -DOUT=... -DREGEX=...
file(REMOVE_RECURSE ${OUT} ${OUT}.partial)
execute_process(COMMAND ${CRACKLE} run ${SCENE} --out ${OUT}
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 2)
  message(FATAL_ERROR "exit status ${rc}, expected 2\nstdout:\n${out}\nstderr:\n${err}")
endif()
if(NOT err MATCHES "${REGEX}")
  message(FATAL_ERROR "stderr does not match '${REGEX}':\n${err}")
endif()
if(out MATCHES "step [0-9]+/")
  message(FATAL_ERROR "the run stepped before refusing:\n${out}")
endif()
foreach(path ${OUT} ${OUT}.partial)
  if(EXISTS ${path})
    message(FATAL_ERROR "${path} exists: a run refused before its first step writes nothing")
  endif()
endforeach()
message(STATUS "ok: refused before the first step; ${err}")
