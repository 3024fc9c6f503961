# The crack laws driven directly on a hand-built model of two triangles and one crack element
# (linked from the plugin's library); the plugin module is loaded as well.
crackle_add_test(test_fracture
  test_curves.cpp test_energy.cpp test_damage.cpp test_time_step.cpp test_plugin.cpp test_brazilian.cpp test_scenes.cpp
  test_vector_loop.cpp)
target_include_directories(test_fracture PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(test_fracture PRIVATE crackle_fracture_laws yaml-cpp)
# The Brazilian disc scene needs the bulk law and the loads too.
foreach(plugin crackle_fracture crackle_elastic crackle_loads crackle_seismicity)
  if(TARGET ${plugin})
    add_dependencies(test_fracture ${plugin})
  endif()
endforeach()
