crackle_add_test(test_params test_units.cpp test_validate.cpp test_params_doc.cpp test_overrides.cpp)
target_link_libraries(test_params PRIVATE yaml-cpp)
