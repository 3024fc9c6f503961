crackle_add_test(test_mesh_io test_mesh_build.cpp test_mesh_read.cpp test_results_writer.cpp
  test_mesh_bounds.cpp mesh_test_util.cpp)
target_link_libraries(test_mesh_io PRIVATE HDF5::HDF5 yaml-cpp)
# test_mesh_bounds checks the core's internal triangle estimate against Gmsh's count.
target_include_directories(test_mesh_io PRIVATE ${PROJECT_SOURCE_DIR}/core/mesh)
