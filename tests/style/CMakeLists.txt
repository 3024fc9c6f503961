# The committed .clang-format describes the tree: every C++ file is as clang-format 14 lays it out.
add_test(NAME style_sources_match_clang_format
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/check_format.sh ${PROJECT_SOURCE_DIR})
