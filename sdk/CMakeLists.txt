# The SDK: the crack-law helpers every crack law of the tree is built from, public headers
# (crackle/sdk/*.hpp) and a static library (the shared CohesiveLaw code, compiled into each law's
# module with hidden visibility), added to crackle::sdk; and the CMake package that lets a
# plugin be built outside the tree: find_package(crackle) -> crackle::sdk, crackle_add_plugin.
add_library(crackle_cohesive STATIC src/cohesive_law.cpp)
add_library(crackle::cohesive ALIAS crackle_cohesive)
target_include_directories(crackle_cohesive PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(crackle_cohesive PUBLIC crackle_core)
target_compile_options(crackle_cohesive PRIVATE ${CRACKLE_WARNINGS} ${CRACKLE_OPT})
set_target_properties(crackle_cohesive PROPERTIES EXPORT_NAME cohesive
  CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON POSITION_INDEPENDENT_CODE ON)
target_link_libraries(crackle_sdk INTERFACE crackle_cohesive)

# crackle-law-test: one crack law on the two-triangle pair against a YAML file of expectations
# (crackle_add_law_test in CracklePlugin.cmake registers one as a ctest, in the tree and out).
add_executable(crackle_law_test law_test/crackle_law_test.cpp)
add_executable(crackle::law_test ALIAS crackle_law_test)
target_include_directories(crackle_law_test PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(crackle_law_test PRIVATE crackle_core yaml-cpp)
target_compile_options(crackle_law_test PRIVATE ${CRACKLE_WARNINGS} ${CRACKLE_OPT})
set_target_properties(crackle_law_test PROPERTIES OUTPUT_NAME crackle-law-test EXPORT_NAME law_test
  RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)

# Install: headers, libraries and the package (lib/cmake/crackle).
include(CMakePackageConfigHelpers)
set(crackle_cmake_dir ${CMAKE_INSTALL_LIBDIR}/cmake/crackle)
install(DIRECTORY include/crackle DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(TARGETS crackle_core crackle_sdk crackle_cohesive crackle_seismology crackle_law_test EXPORT crackleTargets
  RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR}
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
  INCLUDES DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(EXPORT crackleTargets NAMESPACE crackle:: DESTINATION ${crackle_cmake_dir})
configure_package_config_file(cmake/crackleConfig.cmake.in ${PROJECT_BINARY_DIR}/crackleConfig.cmake
  INSTALL_DESTINATION ${crackle_cmake_dir})
write_basic_package_version_file(${PROJECT_BINARY_DIR}/crackleConfigVersion.cmake
  VERSION ${PROJECT_VERSION} COMPATIBILITY ExactVersion)
install(FILES ${PROJECT_BINARY_DIR}/crackleConfig.cmake ${PROJECT_BINARY_DIR}/crackleConfigVersion.cmake
  ${PROJECT_SOURCE_DIR}/cmake/CracklePlugin.cmake DESTINATION ${crackle_cmake_dir})

if(CRACKLE_BUILD_SDK_EXAMPLES)
  add_subdirectory(examples)
endif()
