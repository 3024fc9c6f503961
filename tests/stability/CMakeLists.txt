# The stability suite (issue 11): hard but legitimate scenes run to their end through the
# `crackle run` CLI with no NaN, no inverted triangle and a bounded energy residual, and the
# same scenes pushed past their limit stopped by a guard (exit 3) that names the cause.
crackle_add_test(test_stability test_gravity.cpp)
foreach(plugin crackle_elastic crackle_loads crackle_fracture crackle_contact)
  add_dependencies(test_stability ${plugin})
endforeach()
