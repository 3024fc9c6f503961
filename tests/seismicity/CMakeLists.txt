crackle_add_test(test_seismicity
  test_kde.cpp test_bvalue.cpp test_dvalue.cpp test_catalog.cpp test_clustering.cpp test_detector.cpp
  test_figure_process.cpp test_moment_tensor.cpp test_pipeline.cpp)
target_link_libraries(test_seismicity PRIVATE crackle_seismology HDF5::HDF5 yaml-cpp)
# The pipeline tests load the plugin from the build tree.
add_dependencies(test_seismicity crackle_seismicity)

# `crackle post --catalog` from the command line: refusals with exit 2 and the place named,
# and the default pipeline's summary.json and FMD figure.
set(seis_data ${CMAKE_CURRENT_SOURCE_DIR}/data)
set(seis_out ${PROJECT_BINARY_DIR}/tests/seismicity_cli)
foreach(case_regex
    "missing_column|missing_column.csv:1:1: error: missing column 'y_m'"
    "empty|empty.csv:[0-9]+:1: error: empty catalogue"
    "text_in_number|text_in_number.csv:4:7: error: column 'y_m': 'two' is not a number"
    "huge_magnitude|huge_magnitude.csv:3:11: error: column 'magnitude': magnitude 1e12 is outside \\[-20, 12\\]")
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
# A directory given as the catalogue.
add_test(NAME seismicity_cli_refuses_directory
         COMMAND ${CMAKE_COMMAND} -DCRACKLE=$<TARGET_FILE:crackle> -DCSV=${seis_data} -DOUT=${seis_out}/directory
                 -DEXPECT_RC=2 "-DEXPECT_REGEX=data: error: is a directory, not a catalogue file"
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/cli_check.cmake)
# 30 equal magnitudes: the run succeeds, b_value is recorded as not estimable with the reason,
# and stderr warns; no b = 2 log10(e) / dM.
add_test(NAME seismicity_cli_equal_magnitudes_b_not_estimable
         COMMAND ${CMAKE_COMMAND} -DCRACKLE=$<TARGET_FILE:crackle> -DCSV=${seis_data}/equal_magnitudes.csv
                 -DOUT=${seis_out}/equal -DEXPECT_RC=0 -DEXPECT_NOT_ESTIMABLE=b_value
                 "-DEXPECT_REGEX=warning: post.b_value \\(b_value\\): b-value: all 30 events at or above Mc = -1.3 lie in one bin of width 0.1: with no magnitude spread b is not estimable"
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/cli_check.cmake)
set_tests_properties(seismicity_cli_equal_magnitudes_b_not_estimable PROPERTIES ENVIRONMENT "CRACKLE_PLUGIN_PATH=")
