# The fracture_flow driver: its flow network against Poiseuille's law (no mechanics), and scenes
# through the kernel: mass balance with leak-off, shut-in, KGD in the viscosity-dominated regime,
# and the small-viscosity limit against the lumped `injection` driver.
crackle_add_test(test_fracture_flow test_flow_network.cpp test_fracture_flow.cpp test_kgd_viscosity.cpp
                  test_perforation_split.cpp)
target_include_directories(test_fracture_flow PRIVATE ${CMAKE_CURRENT_SOURCE_DIR} ${PROJECT_SOURCE_DIR}/tests/fluid)
target_link_libraries(test_fracture_flow PRIVATE crackle_wet_cavity crackle_time_history)
foreach(plugin crackle_fluid crackle_elastic crackle_loads crackle_fracture)
  add_dependencies(test_fracture_flow ${plugin})
endforeach()

# crackle check prints the dimensionless toughness of a rate-controlled fracture_flow scene.
add_test(NAME cli_fracture_flow_check_prints_K_m COMMAND ${CMAKE_COMMAND} -DCODE=0
  "-DREGEX=fluid regime: K_m = K' / \\(E'\\^3 mu' Q\\)\\^\\(1/4\\) = 0\\.235 .*viscosity dominated"
  "-DCOMMAND=$<TARGET_FILE:crackle>;check;${PROJECT_SOURCE_DIR}/configs/verification/kgd_viscosity.yaml"
  -P ${PROJECT_SOURCE_DIR}/tests/kernel/expect_exit.cmake)
