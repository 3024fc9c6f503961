crackle_add_plugin(crackle_verification register.cpp wave_speed_probe.cpp brazilian_strength_probe.cpp
  fracture_energy_probe.cpp sneddon_probe.cpp kgd_probe.cpp)

# The sweep's plotting script: beside the build tree's bin/ as in the install tree (share/crackle).
file(GLOB CRACKLE_VERIFICATION_SCRIPTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/scripts/*.py)
foreach(script ${CRACKLE_VERIFICATION_SCRIPTS})
  get_filename_component(script_name ${script} NAME)
  configure_file(${script} ${PROJECT_BINARY_DIR}/share/crackle/${script_name} COPYONLY)
endforeach()
install(FILES ${CRACKLE_VERIFICATION_SCRIPTS} DESTINATION ${CMAKE_INSTALL_DATADIR}/crackle)
