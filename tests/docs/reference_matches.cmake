# -DBUILD_DIR -DPREFIX -DREFERENCE -DOUT: the build installed into PREFIX, its
# `crackle plugins --markdown` into OUT, compared with REFERENCE.
file(REMOVE_RECURSE ${PREFIX})
execute_process(COMMAND ${CMAKE_COMMAND} --install ${BUILD_DIR} --prefix ${PREFIX} RESULT_VARIABLE rc
                OUTPUT_QUIET ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "cmake --install ${BUILD_DIR} --prefix ${PREFIX} failed (${rc}): ${err}")
endif()
execute_process(COMMAND ${PREFIX}/bin/crackle plugins --markdown OUTPUT_FILE ${OUT} RESULT_VARIABLE rc ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "crackle plugins --markdown failed (${rc}): ${err}")
endif()
execute_process(COMMAND ${CMAKE_COMMAND} -E compare_files ${OUT} ${REFERENCE} RESULT_VARIABLE differ)
if(NOT differ)
  file(REMOVE_RECURSE ${PREFIX})
else()
  message(FATAL_ERROR "${REFERENCE} is not what an installed `crackle plugins --markdown` prints (${OUT}); "
                      "regenerate it: cp ${OUT} docs/reference.md (or cmake --install build --prefix DIR && "
                      "CRACKLE_PLUGIN_PATH= DIR/bin/crackle plugins --markdown > docs/reference.md)")
endif()
