# libcrackle_core: registries, parameters, time loop, I/O and the plugin loader. No physics.
file(GLOB CRACKLE_CORE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(crackle_core SHARED ${CRACKLE_CORE_SOURCES})
add_library(crackle::core ALIAS crackle_core)
target_include_directories(crackle_core PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_compile_definitions(crackle_core PUBLIC BOOST_DLL_USE_STD_FS
  PRIVATE CRACKLE_VERSION_STRING="${PROJECT_VERSION}"
          CRACKLE_COMPILER_STRING="${CMAKE_CXX_COMPILER_ID}-${CMAKE_CXX_COMPILER_VERSION}")
target_compile_options(crackle_core PRIVATE ${CRACKLE_WARNINGS} ${CRACKLE_OPT})
target_link_libraries(crackle_core
  PUBLIC Eigen3::Eigen nlohmann_json::nlohmann_json OpenMP::OpenMP_CXX
  PRIVATE yaml-cpp Boost::boost Boost::filesystem ${CMAKE_DL_LIBS}
          HDF5::HDF5 crackle_gmsh PkgConfig::FFTW3)
set_target_properties(crackle_core PROPERTIES OUTPUT_NAME crackle_core)
# yaml-cpp is part of the core's interface (validate() takes a YAML::Node).
target_link_libraries(crackle_core PUBLIC yaml-cpp)

file(GLOB CRACKLE_CLI_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cli/*.cpp)
add_executable(crackle ${CRACKLE_CLI_SOURCES})
target_link_libraries(crackle PRIVATE crackle_core Boost::program_options yaml-cpp)
target_compile_options(crackle PRIVATE ${CRACKLE_WARNINGS} ${CRACKLE_OPT})
target_compile_definitions(crackle PRIVATE CRACKLE_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

install(TARGETS crackle_core crackle
  RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR}
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(DIRECTORY include/crackle DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
