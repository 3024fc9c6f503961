# crackle_add_plugin(NAME SOURCES...): a plugin shared library, loaded at run time by Boost.DLL.
# Hidden visibility: only the two entry points of plugin_export.hpp are exported, so two
# plugins never silently share a symbol.
function(crackle_add_plugin name)
  add_library(${name} MODULE ${ARGN})
  target_link_libraries(${name} PRIVATE crackle::core)
  set_target_properties(${name} PROPERTIES
    PREFIX "lib"
    CXX_VISIBILITY_PRESET hidden
    VISIBILITY_INLINES_HIDDEN ON
    LIBRARY_OUTPUT_DIRECTORY ${CRACKLE_PLUGIN_OUTPUT_DIR}
    INSTALL_RPATH "$ORIGIN/..")
  if(TARGET crackle_core)
    target_compile_options(${name} PRIVATE ${CRACKLE_WARNINGS} ${CRACKLE_OPT})
  endif()
  target_compile_definitions(${name} PRIVATE
    CRACKLE_CORE_VERSION_STRING="${crackle_VERSION}"
    CRACKLE_COMPILER_STRING="${CMAKE_CXX_COMPILER_ID}-${CMAKE_CXX_COMPILER_VERSION}")
  install(TARGETS ${name} LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}/crackle)
  set_property(GLOBAL APPEND PROPERTY CRACKLE_PLUGINS ${name})
endfunction()
