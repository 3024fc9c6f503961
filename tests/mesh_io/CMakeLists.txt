crackle_add_test(test_mesh_io test_mesh_build.cpp test_mesh_read.cpp test_results_writer.cpp
  mesh_test_util.cpp)
target_link_libraries(test_mesh_io PRIVATE HDF5::HDF5 yaml-cpp)
