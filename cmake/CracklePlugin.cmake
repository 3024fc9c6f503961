# crackle_add_plugin(NAME [SOURCES] src...): a plugin module, loaded at run time by Boost.DLL.
# The same function builds the plugins of the tree and, installed beside crackleConfig.cmake,
# a user's plugins against find_package(crackle). Hidden visibility: only the two entry points
# of plugin_export.hpp are exported, so two plugins never silently share a symbol. The ABI and
# compiler identity a plugin reports come from the compiler's own macros (plugin_export.hpp).
function(crackle_add_plugin name)
  cmake_parse_arguments(arg "" "" "SOURCES" ${ARGN})
  add_library(${name} MODULE ${arg_SOURCES} ${arg_UNPARSED_ARGUMENTS})
  set_target_properties(${name} PROPERTIES
    PREFIX "lib"
    CXX_VISIBILITY_PRESET hidden
    VISIBILITY_INLINES_HIDDEN ON)
  target_compile_features(${name} PRIVATE cxx_std_20)
  if(TARGET crackle_core)  # in the tree
    target_link_libraries(${name} PRIVATE crackle_sdk)
    target_compile_options(${name} PRIVATE ${CRACKLE_WARNINGS} ${CRACKLE_OPT})
    set_target_properties(${name} PROPERTIES
      LIBRARY_OUTPUT_DIRECTORY ${CRACKLE_PLUGIN_OUTPUT_DIR}
      INSTALL_RPATH "$ORIGIN/..")
    if(CRACKLE_PLUGIN_EXAMPLE)  # an example of sdk/examples: in a folder of its own, not installed
      set_target_properties(${name} PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${CRACKLE_EXAMPLE_PLUGIN_DIR})
      set_property(GLOBAL APPEND PROPERTY CRACKLE_EXAMPLE_PLUGINS ${name})
    else()
      install(TARGETS ${name} LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}/crackle)
      set_property(GLOBAL APPEND PROPERTY CRACKLE_PLUGINS ${name})
    endif()
  else()  # against an installed crackle
    target_link_libraries(${name} PRIVATE crackle::sdk)
    # No build type would mean no optimisation (a crack law's loop ran 5.5 times slower): Release's
    # flags then, as crackle's own plugins have. A build type given is the user's choice.
    get_property(multi_config GLOBAL PROPERTY GENERATOR_IS_MULTI_CONFIG)
    if(NOT multi_config AND NOT CMAKE_BUILD_TYPE)
      separate_arguments(release_flags NATIVE_COMMAND "${CMAKE_CXX_FLAGS_RELEASE}")
      target_compile_options(${name} PRIVATE ${release_flags})
      message(STATUS "crackle_add_plugin(${name}): no CMAKE_BUILD_TYPE given, built with Release's flags "
                     "(${CMAKE_CXX_FLAGS_RELEASE})")
    endif()
    install(TARGETS ${name} LIBRARY DESTINATION lib/crackle)
  endif()
endfunction()

# crackle_add_plugin_library(NAME SOURCES...): the code of a plugin of the tree as an object
# library (its folder on the include path), which the plugin's thin module (crackle_add_plugin
# with its register.cpp) and the tests link; no test compiles a plugin's sources by name.
function(crackle_add_plugin_library name)
  add_library(${name} OBJECT ${ARGN})
  target_link_libraries(${name} PUBLIC crackle_sdk)
  target_include_directories(${name} PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
  target_compile_options(${name} PRIVATE ${CRACKLE_WARNINGS} ${CRACKLE_OPT})
  set_target_properties(${name} PROPERTIES
    CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON POSITION_INDEPENDENT_CODE ON)
endfunction()

# crackle_add_law_test(NAME LAW.yaml [PLUGIN target]): a ctest that runs crackle-law-test on the
# file (a crack law on the two-triangle pair against the tractions, damage and dissipated energy
# it expects; sdk/README.md, "Test a crack law"), with the plugin's folder on CRACKLE_PLUGIN_PATH.
function(crackle_add_law_test name yaml)
  cmake_parse_arguments(arg "" "PLUGIN" "" ${ARGN})
  set(folder "")
  if(arg_PLUGIN)
    set(folder $<TARGET_FILE_DIR:${arg_PLUGIN}>)
  endif()
  add_test(NAME ${name} COMMAND ${CMAKE_COMMAND} -E env CRACKLE_PLUGIN_PATH=${folder}
    $<TARGET_FILE:crackle::law_test> ${yaml})
endfunction()
