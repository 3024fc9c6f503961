# A crack law built outside crackle's tree: cmake -S . -B build -DCMAKE_PREFIX_PATH=<crackle prefix>
cmake_minimum_required(VERSION 3.20)
project(linear_softening LANGUAGES CXX)
find_package(crackle REQUIRED)
crackle_add_plugin(linear_softening SOURCES linear_softening.cpp)
# Its check, as the tree's laws have theirs: ctest --test-dir build runs law_test.yaml.
enable_testing()
crackle_add_law_test(law_linear_softening ${CMAKE_CURRENT_SOURCE_DIR}/law_test.yaml PLUGIN linear_softening)
