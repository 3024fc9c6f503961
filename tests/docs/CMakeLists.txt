# docs/reference.md is what an installed `crackle plugins --markdown` prints (the product's
# plugins, not the SDK examples the tree builds beside them): a parameter declared, renamed or
# re-documented without regenerating the reference fails here.
add_test(NAME docs_reference_matches_plugins_markdown
  COMMAND ${CMAKE_COMMAND} -DBUILD_DIR=${PROJECT_BINARY_DIR} -DPREFIX=${PROJECT_BINARY_DIR}/tests/reference_install
          -DREFERENCE=${PROJECT_SOURCE_DIR}/docs/reference.md
          -DOUT=${PROJECT_BINARY_DIR}/tests/reference.md -P ${CMAKE_CURRENT_SOURCE_DIR}/reference_matches.cmake)
set_tests_properties(docs_reference_matches_plugins_markdown PROPERTIES ENVIRONMENT "CRACKLE_PLUGIN_PATH=")
