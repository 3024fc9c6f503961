# One doctest executable per folder; each is registered with ctest.
find_path(DOCTEST_INCLUDE_DIR doctest/doctest.h REQUIRED)
add_library(crackle_doctest_main STATIC ${CMAKE_CURRENT_SOURCE_DIR}/support/doctest_main.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/support/crackle_test.cpp)
target_include_directories(crackle_doctest_main PUBLIC ${DOCTEST_INCLUDE_DIR} ${CMAKE_CURRENT_SOURCE_DIR}/support)
target_link_libraries(crackle_doctest_main PUBLIC crackle_run)
target_compile_definitions(crackle_doctest_main PRIVATE CRACKLE_BINARY_DIR="${PROJECT_BINARY_DIR}"
  CRACKLE_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

# crackle_add_test(NAME SOURCES...): a doctest executable run by ctest from the build tree.
function(crackle_add_test name)
  add_executable(${name} ${ARGN})
  target_link_libraries(${name} PRIVATE crackle_doctest_main)
  target_compile_options(${name} PRIVATE ${CRACKLE_WARNINGS} -O2)
  target_compile_definitions(${name} PRIVATE
    CRACKLE_SOURCE_DIR="${PROJECT_SOURCE_DIR}" CRACKLE_BINARY_DIR="${PROJECT_BINARY_DIR}")
  set_target_properties(${name} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/tests)
  add_test(NAME ${name} COMMAND ${name})
  # One OpenMP thread per test: ctest runs tests side by side, and results do not depend on
  # the thread count (test_determinism checks that with 2 threads).
  set_tests_properties(${name} PROPERTIES ENVIRONMENT "CRACKLE_PLUGIN_PATH=;OMP_NUM_THREADS=1")
endfunction()

file(GLOB children RELATIVE ${CMAKE_CURRENT_SOURCE_DIR} CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*)
list(SORT children)
foreach(child ${children})
  if(NOT child STREQUAL "support" AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${child}/CMakeLists.txt)
    add_subdirectory(${child})
  endif()
endforeach()
