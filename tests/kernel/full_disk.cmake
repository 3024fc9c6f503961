# A full disk is a write error: exit 1 naming the file, no crash, no output folder committed.
# Needs a small tmpfs (mount as root); where mounting is not allowed the test says SKIPPED.
#   -DCRACKLE=... -DSCENES=tests/kernel/scenes -DWORK=<a scratch folder>
file(REMOVE_RECURSE ${WORK})
file(MAKE_DIRECTORY ${WORK}/disk)
set(disk ${WORK}/disk)

function(mount_tmpfs size var)
  execute_process(COMMAND mount -t tmpfs -o size=${size} tmpfs ${disk} RESULT_VARIABLE rc OUTPUT_QUIET ERROR_QUIET)
  set(${var} ${rc} PARENT_SCOPE)
endfunction()

function(unmount)
  execute_process(COMMAND umount ${disk} RESULT_VARIABLE rc OUTPUT_QUIET ERROR_QUIET)
endfunction()

mount_tmpfs(256k mounted)
if(NOT mounted EQUAL 0)
  message(STATUS "SKIPPED: cannot mount a tmpfs here (needs root and the mount permission)")
  return()
endif()

set(failures "")
# Runs one case on a fresh tmpfs of SIZE: exit 1 (no crash), the file named, nothing committed.
function(full_case size regex)
  unmount()
  mount_tmpfs(${size} rc)
  if(NOT rc EQUAL 0)
    set(failures "${failures}\ncannot mount a ${size} tmpfs" PARENT_SCOPE)
    return()
  endif()
  execute_process(COMMAND ${CRACKLE} run ${SCENES}/small_break.yaml --out ${disk}/run --quiet ${ARGN}
                  RESULT_VARIABLE rc OUTPUT_VARIABLE o ERROR_VARIABLE e)
  set(f "")
  if(NOT rc STREQUAL "1")
    set(f "${f}\n${size} ${ARGN}: exit status ${rc}, expected 1\n${o}${e}")
  elseif(NOT "${e}" MATCHES "${regex}")
    set(f "${f}\n${size} ${ARGN}: stderr does not match '${regex}':\n${e}")
  endif()
  if(EXISTS ${disk}/run)
    set(f "${f}\n${size} ${ARGN}: ${disk}/run was committed although a write failed")
  endif()
  set(failures "${failures}${f}" PARENT_SCOPE)
endfunction()

# The field outputs (655 KiB estimated: 6 outputs, the 200 steps at the default safety 0.9) do not fit: refused before the first step, exit 2.
unmount()
mount_tmpfs(256k rc)
execute_process(COMMAND ${CRACKLE} run ${SCENES}/small_break.yaml --out ${disk}/run --quiet
                RESULT_VARIABLE rc OUTPUT_VARIABLE o ERROR_VARIABLE e)
if(NOT rc EQUAL 2 OR NOT e MATCHES "error: the run would write about 655 KiB: the field outputs .* more than 2[0-9.]+ KiB free where it writes")
  set(failures "${failures}\n256k: exit status ${rc}, expected 2 with the disk estimate:\n${e}")
endif()
# Written anyway (--max-disk): results.h5 does not fit (HDF5 1.10 used to crash at exit after
# "H5Fflush failed").
full_case(256k "run.partial/results.h5: cannot write: .*No space left on device" --max-disk 1T)
# No field output; events.csv does not fit (was taken for a bad catalogue: "expected 14 fields").
full_case(8k "run.partial/events.csv: cannot write: it holds [0-9]+ of the [0-9]+ events" --set output.enabled=false)
unmount()
if(failures)
  message(FATAL_ERROR "${failures}")
endif()
message(STATUS "ok: a full disk is exit 1 naming the file")
