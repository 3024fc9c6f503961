# The crack laws driven directly on a hand-built model of two triangles and one crack element.
# The laws are compiled in (a MODULE cannot be linked); the plugin library is loaded as well.
set(fracture_dir ${PROJECT_SOURCE_DIR}/plugins/fracture)
crackle_add_test(test_fracture
  test_curves.cpp test_energy.cpp test_damage.cpp test_time_step.cpp test_plugin.cpp test_brazilian.cpp test_scenes.cpp
  ${fracture_dir}/cohesive_law.cpp ${fracture_dir}/mode_I_cohesive.cpp
  ${fracture_dir}/mode_II_slip_weakening.cpp ${fracture_dir}/mixed_mode.cpp)
target_include_directories(test_fracture PRIVATE ${fracture_dir} ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(test_fracture PRIVATE yaml-cpp)
# The Brazilian disc scene needs the bulk law and the loads too.
foreach(plugin crackle_fracture crackle_elastic crackle_loads crackle_seismicity)
  if(TARGET ${plugin})
    add_dependencies(test_fracture ${plugin})
  endif()
endforeach()
