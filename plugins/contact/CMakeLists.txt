# The contact engine is an object library so that tests/contact can drive it directly.
add_library(crackle_contact_engine OBJECT contact_surface.cpp face_grid.cpp contact_engine.cpp)
target_link_libraries(crackle_contact_engine PUBLIC crackle::core)
target_include_directories(crackle_contact_engine PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_options(crackle_contact_engine PRIVATE ${CRACKLE_WARNINGS} ${CRACKLE_OPT})
set_target_properties(crackle_contact_engine PROPERTIES
  CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON)

crackle_add_plugin(crackle_contact penalty_contact.cpp register.cpp)
target_link_libraries(crackle_contact PRIVATE crackle_contact_engine)
