# Reference results: each verification scene run through the CLI, its summary.json
# keys against tests/gold/NAME.yaml with per-key tolerances (gold.py says how to update one).
file(GLOB gold_files CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.yaml)
foreach(gold ${gold_files})
  get_filename_component(name ${gold} NAME_WE)
  add_test(NAME gold_${name} COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/gold.py $<TARGET_FILE:crackle>
           ${gold} ${PROJECT_BINARY_DIR}/tests/gold/${name})
  set_tests_properties(gold_${name} PROPERTIES LABELS gold ENVIRONMENT "CRACKLE_PLUGIN_PATH=;OMP_NUM_THREADS=1")
endforeach()
