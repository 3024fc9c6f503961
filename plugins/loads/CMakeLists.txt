crackle_add_plugin(crackle_loads
  register.cpp boundary_set.cpp time_history.cpp
  in_situ_stress.cpp fixed_boundary.cpp prescribed_velocity.cpp boundary_traction.cpp absorbing_boundary.cpp
  initial_velocity.cpp gravity.cpp)
