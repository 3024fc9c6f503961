# docs/reference.md is what the tree's `crackle plugins --markdown` prints (the plugins that ship;
# the SDK examples are built in a folder of their own and document themselves in sdk/examples; no
# CRACKLE_PLUGIN_PATH): a parameter declared, renamed or re-documented without regenerating the
# reference fails here, in every build with tests.
add_test(NAME docs_reference_matches_plugins_markdown
  COMMAND ${CMAKE_COMMAND} -DCRACKLE=$<TARGET_FILE:crackle> -DREFERENCE=${PROJECT_SOURCE_DIR}/docs/reference.md
          -DOUT=${PROJECT_BINARY_DIR}/tests/reference.md -P ${CMAKE_CURRENT_SOURCE_DIR}/reference_matches.cmake)
set_tests_properties(docs_reference_matches_plugins_markdown PROPERTIES ENVIRONMENT "CRACKLE_PLUGIN_PATH=")
