# The kernel by role, one folder each (docs/architecture.md, "The kernel's libraries"):
#   loop/    Simulation, Model, stages, the plugin loader and registry, the energy guard
#   params/  declarations, validation, units, docs from declarations, errors
#   io/      HDF5/XDMF output, fields, the plugins' checkpoint state, checksums
#   mesh/    geometry, Gmsh meshing and .msh reading, discretisation into FDEM arrays and tiles
#   run/     scene loading, the run and its output folder, the checkpoint, resource estimates
#   cli/     the crackle executable
# libcrackle_core (loop, params, io) is what a plugin links; libcrackle_mesh alone links Gmsh;
# libcrackle_run holds what the executable and the tests need besides. No physics in any.
function(crackle_role_sources var)
  set(all "")
  foreach(role ${ARGN})
    file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${role}/*.cpp)
    list(APPEND all ${sources})
  endforeach()
  # The fuzzers' coverage hooks (CRACKLE_FUZZ) on what reads their inputs, not on the per-step
  # loops that no fuzzer runs and the sanitized suite spends its time in.
  if(CRACKLE_FUZZ_COVERAGE)
    foreach(src ${all})
      get_filename_component(src_name ${src} NAME)
      if(NOT src_name MATCHES "^(simulation|energy_balance|triangle_stress|state)\\.cpp$")
        set_property(SOURCE ${src} APPEND PROPERTY COMPILE_OPTIONS ${CRACKLE_FUZZ_COVERAGE})
      endif()
    endforeach()
  endif()
  set(${var} ${all} PARENT_SCOPE)
endfunction()

# crackle/version.hpp: the version the kernel and every plugin compiled against it report.
configure_file(include/crackle/version.hpp.in ${PROJECT_BINARY_DIR}/include/crackle/version.hpp @ONLY)

crackle_role_sources(core_sources loop params io)
add_library(crackle_core SHARED ${core_sources})
add_library(crackle::core ALIAS crackle_core)
set_target_properties(crackle_core PROPERTIES EXPORT_NAME core OUTPUT_NAME crackle_core)
target_include_directories(crackle_core PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<BUILD_INTERFACE:${PROJECT_BINARY_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
# loop/ and params/ too: Highway's foreach_target includes vector_loops.cpp again by name, once
# per target; params/ holds the validation's private headers.
target_include_directories(crackle_core PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/loop ${CMAKE_CURRENT_SOURCE_DIR}/params)
target_compile_definitions(crackle_core PUBLIC BOOST_DLL_USE_STD_FS)
# Named in the message that refuses a plugin built with another compiler.
target_compile_definitions(crackle_core PRIVATE CRACKLE_CXX_COMPILER="${CMAKE_CXX_COMPILER}")
target_compile_options(crackle_core PRIVATE ${CRACKLE_WARNINGS} ${CRACKLE_OPT})
# yaml-cpp is part of the core's interface (validate() takes a YAML::Node).
target_link_libraries(crackle_core
  PUBLIC nlohmann_json::nlohmann_json OpenMP::OpenMP_CXX yaml-cpp
  PRIVATE Boost::boost Boost::filesystem ${CMAKE_DL_LIBS} HDF5::HDF5 hwy::hwy)

crackle_role_sources(mesh_sources mesh)
add_library(crackle_mesh SHARED ${mesh_sources})
target_include_directories(crackle_mesh PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/mesh)
target_compile_options(crackle_mesh PRIVATE ${CRACKLE_WARNINGS} ${CRACKLE_OPT})
target_link_libraries(crackle_mesh PUBLIC crackle_core PRIVATE crackle_gmsh)

crackle_role_sources(run_sources run)
add_library(crackle_run SHARED ${run_sources})
target_compile_options(crackle_run PRIVATE ${CRACKLE_WARNINGS} ${CRACKLE_OPT})
target_link_libraries(crackle_run PUBLIC crackle_mesh crackle_core PRIVATE Boost::boost HDF5::HDF5)
find_library(METIS_LIBRARY metis REQUIRED)  # check --ranks: METIS's split beside the curve's (libmetis-dev)
target_link_libraries(crackle_run PRIVATE ${METIS_LIBRARY})
if(CRACKLE_MPI)  # only run/mpi_ranks.cpp speaks MPI; the rest sees crackle::Communicator
  target_link_libraries(crackle_run PRIVATE MPI::MPI_CXX)
  target_compile_definitions(crackle_run PRIVATE CRACKLE_WITH_MPI)
  if(CRACKLE_PARALLEL_HDF5)  # and run/parallel_fields.cpp, for parallel HDF5's file access
    target_compile_definitions(crackle_run PRIVATE CRACKLE_PARALLEL_HDF5)
  endif()
endif()
# Not for plugins: installed for the executable, not exported with the SDK.
install(TARGETS crackle_mesh crackle_run LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})

file(GLOB CRACKLE_CLI_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cli/*.cpp)
add_executable(crackle ${CRACKLE_CLI_SOURCES})
# `crackle post` reaches the post-processing through the plugin that provides it, like a run.
target_link_libraries(crackle PRIVATE crackle_run Boost::program_options yaml-cpp hwy::hwy)
# Highway's foreach_target includes peak_probe.cpp again by name, once per instruction set.
target_include_directories(crackle PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/cli)
target_compile_options(crackle PRIVATE ${CRACKLE_WARNINGS} ${CRACKLE_OPT})
target_compile_definitions(crackle PRIVATE CRACKLE_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

# crackle_core itself is installed with the package's exported targets (sdk/CMakeLists.txt).
install(TARGETS crackle RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(DIRECTORY include/crackle DESTINATION ${CMAKE_INSTALL_INCLUDEDIR} FILES_MATCHING PATTERN "*.hpp")
install(FILES ${PROJECT_BINARY_DIR}/include/crackle/version.hpp DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/crackle)

# crackle::sdk: what a plugin builds against (the kernel's interfaces; sdk/ adds its helpers).
add_library(crackle_sdk INTERFACE)
add_library(crackle::sdk ALIAS crackle_sdk)
target_link_libraries(crackle_sdk INTERFACE crackle_core Boost::boost)
set_target_properties(crackle_sdk PROPERTIES EXPORT_NAME sdk)
