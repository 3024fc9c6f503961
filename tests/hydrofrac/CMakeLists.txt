# Closed-form checks of the in-situ stress and fluid plugins through the kernel (physics.md
# section 16): Kirsch's hoop stress at an excavated borehole, and the toughness-dominated KGD
# fracture driven by the lumped injection driver.
crackle_add_test(test_hydrofrac test_kirsch.cpp test_kgd.cpp test_linear_stress.cpp)
target_include_directories(test_hydrofrac PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
foreach(plugin crackle_fluid crackle_loads crackle_elastic crackle_fracture)
  if(TARGET ${plugin})
    add_dependencies(test_hydrofrac ${plugin})
  endif()
endforeach()

# The resolution study's chain (configs/sweeps/example*_h.yaml, scripts/hydrofrac_study.py) on
# its smallest variant, to 3.5 ms: about 100 s on one core; too slow under ASan (asan_slow).
add_test(NAME hydrofrac_study_smallest_variant_fills_every_column
  COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/check_study.py $<TARGET_FILE:crackle>
          ${CMAKE_CURRENT_SOURCE_DIR}/sweeps/example1_study_smallest.yaml ${PROJECT_SOURCE_DIR}/scripts/hydrofrac_study.py
          ${PROJECT_BINARY_DIR}/tests/hydrofrac_study)
set_tests_properties(hydrofrac_study_smallest_variant_fills_every_column PROPERTIES
  ENVIRONMENT "CRACKLE_PLUGIN_PATH=;OMP_NUM_THREADS=1" TIMEOUT 600 LABELS asan_slow)
