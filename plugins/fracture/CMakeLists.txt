# The three crack laws of physics.md sections 4-6, in one plugin library.
set(CRACKLE_FRACTURE_LAW_SOURCES
  ${CMAKE_CURRENT_SOURCE_DIR}/cohesive_law.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/mode_I_cohesive.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/mode_II_slip_weakening.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/mixed_mode.cpp)


crackle_add_plugin(crackle_fracture ${CRACKLE_FRACTURE_LAW_SOURCES} register.cpp)
