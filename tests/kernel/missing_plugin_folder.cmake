# -DCRACKLE -DEXAMPLES -DWORK: the SDK examples' scenes copied, unbuilt, into WORK (their
# plugins.paths folder `build` absent), each checked with `crackle check`.
function(check scene code regex)
  execute_process(COMMAND ${CRACKLE} check ${scene} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT rc STREQUAL "${code}" OR NOT "${out}${err}" MATCHES "${regex}")
    message(FATAL_ERROR "${scene}: exit ${rc} (expected ${code}), output not matching '${regex}':\n${out}${err}")
  endif()
  message(STATUS "${scene}: exit ${rc}\n${err}")
endfunction()

file(REMOVE_RECURSE ${WORK})
set(ENV{CRACKLE_PLUGIN_PATH} "")
# A monitor type no library holds: the missing folder is the error before the unknown type, at
# its entry (line 6, column 19 of the scene), and names the build step of the CMakeLists.txt beside.
file(COPY ${EXAMPLES}/first_break DESTINATION ${WORK} PATTERN "build" EXCLUDE)
file(READ ${WORK}/first_break/scene.yaml yaml)
string(REPLACE "type: first_break" "type: my_monitor" yaml "${yaml}")
file(WRITE ${WORK}/first_break/scene.yaml "${yaml}")
set(missing "scene.yaml:6:19: error: plugins.paths\\[0\\]: no folder or library file 'build' \\([^)]*/first_break/build\\): no plugin was loaded from it")
check(${WORK}/first_break/scene.yaml 2
  "${missing}; the scene's folder has a CMakeLists.txt: build its plugin first, against an installed crackle: cmake -S [^ ]*/first_break -B [^ ]*/first_break/build -DCMAKE_PREFIX_PATH=<crackle's install prefix> && cmake --build [^ ]*/first_break/build \\(sdk/README.md\\)\n[^\n]*scene.yaml:22:12: error: unknown monitor type 'my_monitor'")
# No CMakeLists.txt beside it: the folder is named missing, with no build step.
file(REMOVE ${WORK}/first_break/CMakeLists.txt)
check(${WORK}/first_break/scene.yaml 2 "${missing}\n[^\n]*unknown monitor type 'my_monitor'")
# Every type found in the tree's plugins (the tree's crack law for the example's): the folder
# that is not there holds nothing that is needed, and the scene checks.
file(COPY ${EXAMPLES}/linear_softening DESTINATION ${WORK} PATTERN "build" EXCLUDE)
file(READ ${WORK}/linear_softening/scene.yaml yaml)
string(REPLACE "type: linear_softening" "type: mode_I_cohesive" yaml "${yaml}")
file(WRITE ${WORK}/linear_softening/scene.yaml "${yaml}")
check(${WORK}/linear_softening/scene.yaml 0 "linear_softening/scene.yaml: ok")
