crackle_add_test(test_contact test_detection.cpp test_collision.cpp test_friction.cpp
  mini_fem.cpp brute_force.cpp)
target_link_libraries(test_contact PRIVATE crackle_contact_engine)
