# Fluid drivers. The wet cavity (which faces the fluid presses, its volume) and the flow network
# are a plugin library, so that tests drive them directly and both drivers share them, with the
# fluid record (the `fluid` series and fluid_pressure.csv).
crackle_add_plugin_library(crackle_wet_cavity wet_cavity.cpp split_cavity.cpp flow_network.cpp perforation_split.cpp fluid_record.cpp fluid_input.cpp)
target_link_libraries(crackle_wet_cavity PUBLIC crackle_time_history)

crackle_add_plugin(crackle_fluid lumped_injection.cpp fracture_flow.cpp register.cpp)
# (object libraries hand on their objects only to targets that link them directly)
target_link_libraries(crackle_fluid PRIVATE crackle_wet_cavity crackle_time_history)
