crackle_add_plugin(crackle_elastic neo_hookean.cpp neo_hookean_vector.cpp register.cpp)
# Highway's foreach_target includes neo_hookean_vector.cpp again by name, once per instruction set.
target_include_directories(crackle_elastic PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(crackle_elastic PRIVATE hwy::hwy)
# Two roundings for a * b + c, as the scalar loop has on x86-64: the vectorised loop's forces are
# the scalar one's bit for bit.
set_source_files_properties(neo_hookean_vector.cpp PROPERTIES COMPILE_OPTIONS -ffp-contract=off)
