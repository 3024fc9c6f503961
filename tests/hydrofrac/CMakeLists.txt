# Closed-form checks of the in-situ stress and fluid plugins through the kernel (physics.md
# section 16): Kirsch's hoop stress at an excavated borehole, and the toughness-dominated KGD
# fracture driven by the lumped injection driver.
crackle_add_test(test_hydrofrac test_kirsch.cpp test_kgd.cpp)
target_include_directories(test_hydrofrac PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
foreach(plugin crackle_fluid crackle_loads crackle_elastic crackle_fracture)
  if(TARGET ${plugin})
    add_dependencies(test_hydrofrac ${plugin})
  endif()
endforeach()
