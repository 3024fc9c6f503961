# docs/reference.md is what the tree's `crackle plugins --markdown` prints (its plugins, the SDK
# examples it builds beside them among them; no CRACKLE_PLUGIN_PATH): a parameter declared,
# renamed or re-documented without regenerating the reference fails here.
if(NOT CRACKLE_BUILD_SDK_EXAMPLES)
  message(STATUS "docs_reference_matches_plugins_markdown: off (docs/reference.md lists the SDK examples' types)")
  return()
endif()
add_test(NAME docs_reference_matches_plugins_markdown
  COMMAND ${CMAKE_COMMAND} -DCRACKLE=$<TARGET_FILE:crackle> -DREFERENCE=${PROJECT_SOURCE_DIR}/docs/reference.md
          -DOUT=${PROJECT_BINARY_DIR}/tests/reference.md -P ${CMAKE_CURRENT_SOURCE_DIR}/reference_matches.cmake)
set_tests_properties(docs_reference_matches_plugins_markdown PROPERTIES ENVIRONMENT "CRACKLE_PLUGIN_PATH=")
