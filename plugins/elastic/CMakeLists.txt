crackle_add_plugin(crackle_elastic neo_hookean.cpp register.cpp)
