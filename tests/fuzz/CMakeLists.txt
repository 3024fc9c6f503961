# libFuzzer targets (issue 11): the scene loader, the unit parser, the .msh reader and the
# catalogue readers. Built only with -DCRACKLE_FUZZ=ON (clang, ASan + UBSan; see
# cmake/CrackleSanitize.cmake); scripts/fuzz.sh runs them, docs/testing.md tells how.
if(NOT CRACKLE_FUZZ)
  return()
endif()

# crackle_add_fuzzer(NAME SOURCE): bin/fuzz_NAME (beside crackle, so that it finds the plugins
# in ../lib/crackle), its seeds gathered from NAME.seeds into fuzz/NAME/seeds, and a ctest
# fuzz_NAME_seeds that replays them and the reproducers of fixed bugs (regressions/NAME/).
function(crackle_add_fuzzer name source)
  add_executable(fuzz_${name} ${source})
  target_link_libraries(fuzz_${name} PRIVATE crackle::core)
  target_compile_options(fuzz_${name} PRIVATE ${CRACKLE_WARNINGS})
  target_link_options(fuzz_${name} PRIVATE -fsanitize=fuzzer)
  set(seeds ${PROJECT_BINARY_DIR}/fuzz/${name}/seeds)
  file(REMOVE_RECURSE ${seeds})
  file(MAKE_DIRECTORY ${seeds})
  file(STRINGS ${CMAKE_CURRENT_SOURCE_DIR}/${name}.seeds lines)
  set(count 0)
  foreach(line ${lines})
    if(line MATCHES "^#" OR line STREQUAL "")
      continue()
    endif()
    file(GLOB files CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/${line})
    if(NOT files)
      message(FATAL_ERROR "${CMAKE_CURRENT_SOURCE_DIR}/${name}.seeds: '${line}' matches no file")
    endif()
    foreach(f ${files})
      if(name STREQUAL "units")
        # One seed per line: a quantity is one line of text.
        file(STRINGS ${f} quantities)
        foreach(q ${quantities})
          math(EXPR count "${count} + 1")
          file(WRITE ${seeds}/${count} "${q}")
        endforeach()
      else()
        math(EXPR count "${count} + 1")
        get_filename_component(base ${f} NAME)
        configure_file(${f} ${seeds}/${count}-${base} COPYONLY)
      endif()
    endforeach()
  endforeach()
  set(inputs ${seeds})
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/regressions/${name})
    list(APPEND inputs ${CMAKE_CURRENT_SOURCE_DIR}/regressions/${name})
  endif()
  # -runs=0 with folders: every file is executed once, no mutation.
  add_test(NAME fuzz_${name}_seeds COMMAND fuzz_${name} -runs=0 ${inputs})
  set_tests_properties(fuzz_${name}_seeds PROPERTIES LABELS fuzz ENVIRONMENT "CRACKLE_PLUGIN_PATH=;OMP_NUM_THREADS=1")
endfunction()

crackle_add_fuzzer(scene fuzz_scene.cpp)
crackle_add_fuzzer(units fuzz_units.cpp)
crackle_add_fuzzer(msh fuzz_msh.cpp)
crackle_add_fuzzer(catalog fuzz_catalog.cpp)
# The scene fuzzer loads every plugin, as `crackle check` does.
get_property(crackle_plugins GLOBAL PROPERTY CRACKLE_PLUGINS)
add_dependencies(fuzz_scene ${crackle_plugins})
