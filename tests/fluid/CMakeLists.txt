# The fluid drivers through scenes: closed forms (Sneddon, the compliance of a pumped hole), the
# volume balance, stability with a stiff fluid, and the refusals of bad fluid input.
crackle_add_test(test_fluid test_injection.cpp)
target_include_directories(test_fluid PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(test_fluid PRIVATE yaml-cpp)
foreach(plugin crackle_fluid crackle_elastic crackle_loads crackle_fracture crackle_seismicity)
  add_dependencies(test_fluid ${plugin})
endforeach()

# Bad fluid input: exit status 2, the place (here the --set that gives the value), did-you-mean
# where it fits.
set(expect ${PROJECT_SOURCE_DIR}/tests/kernel/expect_exit.cmake)
set(scenes ${CMAKE_CURRENT_SOURCE_DIR}/scenes)
function(fluid_cli_test name regex)
  add_test(NAME ${name} COMMAND ${CMAKE_COMMAND} -DCODE=2 "-DREGEX=${regex}" "-DCOMMAND=${ARGN}" -P ${expect})
endfunction()
set(stiff ${scenes}/stiff_fluid.yaml)
fluid_cli_test(cli_fluid_unknown_source
  "--set fluid.source=wel: error: no edge group 'wel' .*did you mean 'well'"
  $<TARGET_FILE:crackle> check ${stiff} --set fluid.source=wel)
fluid_cli_test(cli_fluid_rate_and_pressure
  "--set fluid.pressure=10 MPa: error: fluid: give exactly one of 'rate' .* or 'pressure'"
  $<TARGET_FILE:crackle> check ${stiff} --set "fluid.pressure=10 MPa")
fluid_cli_test(cli_fluid_negative_modulus
  "--set fluid.fluid_bulk_modulus=-2 GPa: error: 'fluid.fluid_bulk_modulus' = -2 GPa .*out of range"
  $<TARGET_FILE:crackle> check ${stiff} --set "fluid.fluid_bulk_modulus=-2 GPa")
fluid_cli_test(cli_fluid_unknown_key
  "--set fluid.bulk_modulus=2 GPa: error: unknown key 'bulk_modulus' in fluid .*did you mean 'fluid_bulk_modulus'"
  $<TARGET_FILE:crackle> check ${stiff} --set "fluid.bulk_modulus=2 GPa")
fluid_cli_test(cli_fluid_perforation_too_long
  "--set geometry.holes.0.perforations=.*: error: .*perforation.* longer than the domain"
  $<TARGET_FILE:crackle> check ${stiff} --set "geometry.holes.0.perforations=[{direction: 0 deg, length: 0.2 m, width: 1 mm}]")

# Example 2 at a resolution CI affords (6 mm at the hole, 0.1 m away: 11 290 triangles, 2.6 ms),
# with its beds at a third of the rock's strength (docs/hydrofrac.md: with the scene's weaker beds
# the fluid shears the first beds open instead): the main hydraulic fracture (the largest
# connected set of broken intact-rock elements) runs within 20 degrees of vertical, towards
# sigma_1 = sigma_v, across the first beds.
set(strong_bed "{type: mixed_mode, tensile_strength: 2 MPa, cohesion: 7 MPa, friction_angle: 30 deg, G_I: 10 J/m^2, G_II: 50 J/m^2, penalty_factor: 10}")
set(example2_sets "geometry.holes.0.size=6 mm" "geometry.mesh.size=0.1 m" "time.end=2.6 ms" "post=[]"
  "output.enabled=false")
foreach(k RANGE 11)
  list(APPEND example2_sets "cracks.interfaces.${k}.law=${strong_bed}")
endforeach()
add_test(NAME cli_example2_main_fracture_vertical COMMAND ${CMAKE_COMMAND} -DCRACKLE=$<TARGET_FILE:crackle>
  -DSCENE=${PROJECT_SOURCE_DIR}/configs/hydrofrac/example2_bedding.yaml "-DSETS=${example2_sets}"
  -DOUT=${PROJECT_BINARY_DIR}/tests/example2_main_fracture -DSCRIPT=${CMAKE_CURRENT_SOURCE_DIR}/main_fracture.py
  -DMAX_DEGREES=20 -DMIN_ELEMENTS=15 -P ${CMAKE_CURRENT_SOURCE_DIR}/main_fracture.cmake)
set_tests_properties(cli_example2_main_fracture_vertical PROPERTIES ENVIRONMENT "OMP_NUM_THREADS=1")
# Too slow under ASan + UBSan (scripts/sanitize.sh skips the label asan_slow): the seed's example 2
# (2.6 ms of a bedded plate, 73 s in Release) would take about 6 min of the CI's sanitized suite;
# it runs in the Release suite. The bedding interfaces, injection and contact it drives run
# sanitized in test_hydrofrac, test_fracture and the restart tests.
set_tests_properties(cli_example2_main_fracture_vertical PROPERTIES LABELS asan_slow)
