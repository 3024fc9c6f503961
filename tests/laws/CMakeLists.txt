# One YAML per crack law of the tree, run by crackle-law-test (LAMMPS' force-style tests, for
# crack laws): the law alone on the two-triangle pair, against closed-form tractions, damage and
# dissipated energy. crackle_add_law_test gives an out-of-tree law the same check.
file(GLOB law_tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.yaml)
foreach(yaml ${law_tests})
  get_filename_component(name ${yaml} NAME_WE)
  crackle_add_law_test(law_${name} ${yaml})
endforeach()
# The driver can fail: a wrong expectation is exit 1 naming the check, a bad file exit 2 at its key.
set(expect ${PROJECT_SOURCE_DIR}/tests/kernel/expect_exit.cmake)
add_test(NAME law_test_wrong_expectation_fails COMMAND ${CMAKE_COMMAND} -DCODE=1
  "-DREGEX=work per area \\(J/m\\^2\\) +FAIL 22.22[0-9]* \\(expected 20,.*FAILED"
  "-DCOMMAND=$<TARGET_FILE:crackle::law_test>;${CMAKE_CURRENT_SOURCE_DIR}/refused/wrong_energy.yaml" -P ${expect})
add_test(NAME law_test_misspelt_key_refused COMMAND ${CMAKE_COMMAND} -DCODE=2
  "-DREGEX=misspelt_key.yaml:8:33: error: .*'tolerence'.*did you mean 'tolerance'"
  "-DCOMMAND=$<TARGET_FILE:crackle::law_test>;${CMAKE_CURRENT_SOURCE_DIR}/refused/misspelt_key.yaml" -P ${expect})
