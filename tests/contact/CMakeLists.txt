# The contact engine is linked in (a MODULE cannot be linked) and driven on hand-built models;
# test_scene.cpp loads the plugin libraries and runs scenes through the kernel.
crackle_add_test(test_contact test_detection.cpp test_collision.cpp test_friction.cpp test_scene.cpp
  mini_fem.cpp brute_force.cpp)
target_link_libraries(test_contact PRIVATE crackle_contact_engine)
foreach(plugin crackle_contact crackle_elastic crackle_loads crackle_fracture crackle_seismicity)
  if(TARGET ${plugin})
    add_dependencies(test_contact ${plugin})
  endif()
endforeach()
