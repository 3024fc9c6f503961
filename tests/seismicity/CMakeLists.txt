crackle_add_test(test_seismicity
  test_kde.cpp test_bvalue.cpp test_dvalue.cpp test_catalog.cpp test_clustering.cpp test_detector.cpp)
target_link_libraries(test_seismicity PRIVATE HDF5::HDF5 yaml-cpp)
# The pipeline tests load the plugin from the build tree.
add_dependencies(test_seismicity crackle_seismicity)

# `crackle post --catalog` from the command line: refusals with exit 2 and the place named,
# and the default pipeline's summary.json and FMD figure.
set(seis_data ${CMAKE_CURRENT_SOURCE_DIR}/data)
set(seis_out ${PROJECT_BINARY_DIR}/tests/seismicity_cli)
foreach(case_regex
    "missing_column|missing_column.csv:1:1: error: missing column 'y_m'"
    "empty|empty.csv:[0-9]+:1: error: empty catalogue"
    "text_in_number|text_in_number.csv:4:7: error: column 'y_m': 'two' is not a number")
  string(REPLACE "|" ";" parts "${case_regex}")
  list(GET parts 0 case)
  list(GET parts 1 regex)
  add_test(NAME seismicity_cli_refuses_${case}
           COMMAND ${CMAKE_COMMAND} -DCRACKLE=$<TARGET_FILE:crackle> -DCSV=${seis_data}/${case}.csv
                   -DOUT=${seis_out}/${case} -DEXPECT_RC=2 "-DEXPECT_REGEX=${regex}"
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/cli_check.cmake)
endforeach()
add_test(NAME seismicity_cli_default_pipeline
         COMMAND ${CMAKE_COMMAND} -DCRACKLE=$<TARGET_FILE:crackle> -DCSV=${seis_data}/default_columns.csv
                 -DOUT=${seis_out}/default -DEXPECT_RC=0 -DEXPECT_SUMMARY=ON
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/cli_check.cmake)
set_tests_properties(seismicity_cli_default_pipeline PROPERTIES ENVIRONMENT "CRACKLE_PLUGIN_PATH=")
