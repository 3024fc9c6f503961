# The seismology library: catalogue I/O, the post-processing pipeline and its statistics
# (diffusion KDE, b-value, D-value, clustering) and events' moment tensors. A shared library, not in the kernel: the
# seismicity module, `crackle post` and the tests link it; FFTW is linked here for the KDE.
pkg_check_modules(FFTW3 REQUIRED IMPORTED_TARGET fftw3)
file(GLOB CRACKLE_SEISMOLOGY_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/seismology/*.cpp)
add_library(crackle_seismology SHARED ${CRACKLE_SEISMOLOGY_SOURCES})
add_library(crackle::seismology ALIAS crackle_seismology)
target_include_directories(crackle_seismology PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_compile_options(crackle_seismology PRIVATE ${CRACKLE_WARNINGS} ${CRACKLE_OPT} ${CRACKLE_FUZZ_COVERAGE})
target_link_libraries(crackle_seismology PUBLIC crackle::core PRIVATE yaml-cpp HDF5::HDF5 PkgConfig::FFTW3)
set_target_properties(crackle_seismology PROPERTIES EXPORT_NAME seismology)
install(DIRECTORY include/crackle DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})

crackle_add_plugin(crackle_seismicity
  register.cpp figure_support.cpp crack_break.cpp
  spatial_clustering.cpp kde_temporal_clustering.cpp equivalent_events.cpp
  b_value.cpp d_value.cpp
  fmd_figure.cpp density_figure.cpp fracture_map_figure.cpp correlation_figure.cpp)
target_link_libraries(crackle_seismicity PRIVATE crackle_seismology)

# Plotting scripts: beside the build tree's bin/ as in the install tree (share/crackle).
file(GLOB CRACKLE_SEISMICITY_SCRIPTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/scripts/*.py)
foreach(script ${CRACKLE_SEISMICITY_SCRIPTS})
  get_filename_component(script_name ${script} NAME)
  configure_file(${script} ${PROJECT_BINARY_DIR}/share/crackle/${script_name} COPYONLY)
endforeach()
install(FILES ${CRACKLE_SEISMICITY_SCRIPTS} DESTINATION ${CMAKE_INSTALL_DATADIR}/crackle)
