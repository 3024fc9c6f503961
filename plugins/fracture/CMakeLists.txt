# The three crack laws of docs/physics.md sections 4-6, built on the SDK's crack-law helpers
# (sdk/include/crackle/sdk): their code as a library (tests/fracture drives the laws directly),
# and the thin module that registers them.
crackle_add_plugin_library(crackle_fracture_laws
  mode_I_cohesive.cpp mode_II_slip_weakening.cpp mixed_mode.cpp mixed_mode_vector.cpp)
target_link_libraries(crackle_fracture_laws PUBLIC hwy::hwy)
# Two roundings for a * b + c, as the scalar loop has on x86-64: the vectorised loop's results are
# the scalar one's bit for bit.
set_source_files_properties(mixed_mode_vector.cpp PROPERTIES COMPILE_OPTIONS -ffp-contract=off)
crackle_add_plugin(crackle_fracture register.cpp)
target_link_libraries(crackle_fracture PRIVATE crackle_fracture_laws)
