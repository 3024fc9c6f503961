# The output folder policy (docs/geometry-and-output.md, "The output folder"): a run writes into
# OUT.partial and replaces OUT wholly at the end; a run that fails leaves an earlier OUT as it
# was; a folder crackle did not write is refused; `crackle post --out` follows the same policy.
#   -DCRACKLE=... -DSCENES=tests/kernel/scenes -DWORK=<an empty scratch folder>
file(REMOVE_RECURSE ${WORK})
file(MAKE_DIRECTORY ${WORK})
set(out ${WORK}/run)

# Runs crackle with ARGN, requires exit status CODE and stderr/stdout matching REGEX.
function(crackle_expect code regex)
  execute_process(COMMAND ${CRACKLE} ${ARGN} RESULT_VARIABLE rc OUTPUT_VARIABLE o ERROR_VARIABLE e
                  WORKING_DIRECTORY ${WORK})
  if(NOT rc STREQUAL "${code}")
    message(FATAL_ERROR "crackle ${ARGN}: exit status ${rc}, expected ${code}\nstdout:\n${o}\nstderr:\n${e}")
  endif()
  if(NOT "${o}${e}" MATCHES "${regex}")
    message(FATAL_ERROR "crackle ${ARGN}: output does not match '${regex}'\nstdout:\n${o}\nstderr:\n${e}")
  endif()
endfunction()

# "name=sha256;..." of every file in DIR (hidden ones too), sorted.
function(folder_digest dir var)
  file(GLOB_RECURSE files RELATIVE ${dir} LIST_DIRECTORIES false ${dir}/* ${dir}/.*)
  list(SORT files)
  set(d "")
  foreach(f ${files})
    file(SHA256 ${dir}/${f} h)
    list(APPEND d "${f}=${h}")
  endforeach()
  set(${var} "${d}" PARENT_SCOPE)
endfunction()

function(require_absent path why)
  if(EXISTS ${path})
    message(FATAL_ERROR "${path} exists: ${why}")
  endif()
endfunction()

function(require_present path why)
  if(NOT EXISTS ${path})
    message(FATAL_ERROR "${path} is missing: ${why}")
  endif()
endfunction()

# 1. A first run: its results, and no staging folder left.
crackle_expect(0 "wrote" run ${SCENES}/small_break.yaml --out ${out})
foreach(f summary.json results.h5 results.xdmf events.csv fmd.png)
  require_present(${out}/${f} "the first run writes it")
endforeach()
require_absent(${out}.partial "a finished run leaves no staging folder")
require_absent(${out}/.crackle-partial "the staging mark is not committed")
folder_digest(${out} first)

# 2. Runs that fail before the first step leave the first run's files exactly as they were: a step
#    above the stable limit (found after the detectors opened events.csv), an unknown output
#    field, an unknown post-processor type.
crackle_expect(2 "--set time.dt=1ms: error: time step .* exceeds the stable limit"
  run ${SCENES}/small_break.yaml --out ${out} --set time.dt=1ms --quiet)
crackle_expect(2 "error: output.fields: unknown field 'sigma_one'"
  run ${SCENES}/small_break.yaml --out ${out} "--set=output.fields=[displacement, sigma_one]" --quiet)
crackle_expect(2 "error: unknown post-processor type 'b_valeu'"
  run ${SCENES}/small_break.yaml --out ${out} "--set=post=[{name: b, type: b_valeu}]" --quiet)
folder_digest(${out} after)
if(NOT after STREQUAL first)
  message(FATAL_ERROR "a failed run changed the earlier run's folder:\nbefore: ${first}\nafter:  ${after}")
endif()
require_absent(${out}.partial "a run refused before its first step leaves no staging folder")

# 3. A second run of another scene (no crack elements) into the first run's folder replaces it
#    wholly: no events.csv, fmd.png, or file of anyone else's left beside its results.
file(WRITE ${out}/notes.txt "added after the first run\n")
crackle_expect(0 "wrote" run ${SCENES}/small_elastic.yaml --out ${out})
foreach(f events.csv fmd.png fmd.plot.json notes.txt)
  require_absent(${out}/${f} "the second run replaces the first run's folder wholly")
endforeach()
require_present(${out}/results.h5 "the second run's results")
file(READ ${out}/summary.json summary)
string(JSON scene GET "${summary}" scene)
string(JSON triangles GET "${summary}" counts triangles)
string(JSON cracks GET "${summary}" counts crack_elements)
if(NOT scene MATCHES "small_elastic.yaml$" OR NOT cracks EQUAL 0)
  message(FATAL_ERROR "summary.json is not the second run's: scene ${scene}, ${cracks} crack elements")
endif()

# 4. `crackle post RUN --out OTHER` writes a folder of its own (replacing an earlier one wholly);
#    into the run's own folder (even written RUN/) it is an update in place that keeps the run.
crackle_expect(0 "wrote" run ${SCENES}/small_break.yaml --out ${out})
crackle_expect(0 "crackle post: .* -> .*post/summary.json" post ${out} --out ${WORK}/post)
require_present(${WORK}/post/fmd.png "post --out writes the figures")
file(WRITE ${WORK}/post/stale.txt "not the post's\n")
crackle_expect(0 "crackle post:" post ${out} --out ${WORK}/post)
require_absent(${WORK}/post/stale.txt "post --out replaces its folder wholly")
crackle_expect(0 "crackle post:" post ${out} --out ${out}/)
foreach(f results.h5 events.csv summary.json fmd.png)
  require_present(${out}/${f} "post into the run's own folder keeps the run")
endforeach()

# 5. Refusals (exit 2, the folder named): a non-empty folder that crackle did not write, a file,
#    a folder holding the scene, the working folder, a staging folder that is not crackle's.
file(MAKE_DIRECTORY ${WORK}/mine)
file(WRITE ${WORK}/mine/data.txt "someone's data\n")
crackle_expect(2 "mine: error: the output folder is not empty and no crackle command wrote it"
  run ${SCENES}/small_elastic.yaml --out ${WORK}/mine --quiet)
require_present(${WORK}/mine/data.txt "a refused folder is left alone")
require_absent(${WORK}/mine.partial "a refused run leaves no staging folder")
file(WRITE ${WORK}/a_file "")
crackle_expect(2 "a_file: error: the output folder exists and is not a folder"
  run ${SCENES}/small_elastic.yaml --out ${WORK}/a_file --quiet)
file(COPY ${SCENES}/small_elastic.yaml DESTINATION ${out})
crackle_expect(2 "run: error: the output folder holds '.*small_elastic.yaml', which this command reads"
  run ${out}/small_elastic.yaml --out ${out} --quiet)
require_present(${out}/small_elastic.yaml "the scene is not replaced")
crackle_expect(2 "error: not a folder crackle can write its results into"
  run ${SCENES}/small_elastic.yaml --out . --quiet)
file(MAKE_DIRECTORY ${WORK}/other.partial)
file(WRITE ${WORK}/other.partial/x.txt "not crackle's\n")
crackle_expect(2 "other.partial: error: is in the way of the output folder"
  run ${SCENES}/small_elastic.yaml --out ${WORK}/other --quiet)

# 6. What a stopped run left (OUT.partial with the mark of a process that is gone) is removed.
file(MAKE_DIRECTORY ${WORK}/stopped.partial)
file(WRITE ${WORK}/stopped.partial/.crackle-partial "crackle 999999999\n")
file(WRITE ${WORK}/stopped.partial/events.csv "id,time_s\n")
crackle_expect(0 "wrote" run ${SCENES}/small_elastic.yaml --out ${WORK}/stopped)
require_absent(${WORK}/stopped.partial "a stopped run's staging folder is removed by the next run")
require_absent(${WORK}/stopped/events.csv "nothing of the stopped run is committed")

# 7. A write error is exit 1 naming the file: a folder whose parent is a regular file.
crackle_expect(1 "a_file/run.partial: cannot create the folder"
  run ${SCENES}/small_elastic.yaml --out ${WORK}/a_file/run --quiet)
message(STATUS "ok: output folder policy")
