# -DCRACKLE -DREFERENCE -DOUT: `crackle plugins --markdown` into OUT, compared with REFERENCE.
execute_process(COMMAND ${CRACKLE} plugins --markdown OUTPUT_FILE ${OUT} RESULT_VARIABLE rc ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "crackle plugins --markdown failed (${rc}): ${err}")
endif()
execute_process(COMMAND ${CMAKE_COMMAND} -E compare_files ${OUT} ${REFERENCE} RESULT_VARIABLE differ)
if(differ)
  message(FATAL_ERROR "${REFERENCE} is not what `crackle plugins --markdown` prints (${OUT}); regenerate it: "
                      "CRACKLE_PLUGIN_PATH= build/bin/crackle plugins --markdown > docs/reference.md")
endif()
