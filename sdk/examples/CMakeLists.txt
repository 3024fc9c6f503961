# The examples built in crackle's tree (CRACKLE_BUILD_SDK_EXAMPLES), each from the CMakeLists.txt
# a user builds it with outside the tree: find_package(crackle) there finds the package file
# written below, since this tree already defines crackle::sdk, crackle::seismology and
# crackle_add_plugin, which puts each module in lib/crackle-examples (CRACKLE_EXAMPLE_PLUGIN_DIR),
# which the build tree's crackle loads beside lib/crackle, so that the examples' scenes run from
# the tree (their plugins.paths `build` is where a user builds them). The modules are not installed: an installed crackle holds the product's
# plugins, and a user builds an example against it (tests/sdk/sdk_examples.cmake does).
set(crackle_DIR ${CMAKE_CURRENT_BINARY_DIR}/package)
file(CONFIGURE OUTPUT ${crackle_DIR}/crackleConfig.cmake
  CONTENT "# crackle's own tree: its targets and crackle_add_plugin are defined (sdk/examples/CMakeLists.txt).\n")
set(CRACKLE_PLUGIN_EXAMPLE ON)
foreach(example linear_softening first_break b_positive)
  add_subdirectory(${example})
endforeach()
