# Hostile input: each case a scene or command line a user could write by mistake, run
# through the CLI; it asserts the exit status and the key words of the message (the place, the
# key, the numbers), and for runs what summary.json reports. Label `hostile`; each case takes
# about a second.
set(driver ${CMAKE_CURRENT_SOURCE_DIR}/hostile.py)
set(scenes ${CMAKE_CURRENT_SOURCE_DIR}/scenes)
set(flow ${scenes}/small_flow.yaml)
# hostile_case(NAME [driver options] -- crackle arguments): tests/hostile_input/NAME is its folder.
function(hostile_case name)
  add_test(NAME hostile_${name} COMMAND /usr/bin/python3 ${driver} $<TARGET_FILE:crackle>
    ${PROJECT_BINARY_DIR}/tests/hostile_input/${name} ${ARGN})
  set_tests_properties(hostile_${name} PROPERTIES LABELS hostile ENVIRONMENT "CRACKLE_PLUGIN_PATH=;OMP_NUM_THREADS=1")
endfunction()

# The fluid drivers: a rate is at least 0, and so is every factor of its history.
hostile_case(fluid_negative_rate --expect-exit 2
  --expect "--set fluid.rate=-1e-3 m\\^2/s: error: 'fluid.rate' = -1e-3 m\\^2/s .*out of range: must be >= 0"
  -- check ${flow} "--set=fluid.rate=-1e-3 m^2/s")
hostile_case(injection_negative_rate --expect-exit 2 --nothing-written out
  --expect "error: 'fluid.rate' = -1e-3 m\\^2/s .*out of range: must be >= 0" --absent "step [0-9]+/"
  -- run ${flow} --out {work}/out "--set=fluid={type: injection, source: notch, rate: -1e-3 m^2/s}")
hostile_case(fluid_history_below_zero --expect-exit 2
  --expect "error: 'fluid.history.values' entry 1 = -0.5 is below 0: the factor on the rate may fall to 0"
  -- check ${flow} "--set=fluid.history={shape: table, times: [0, 1 ms], values: [1, -0.5]}")
hostile_case(fluid_history_ricker --expect-exit 2
  --expect "error: 'fluid.history.shape': a ricker history swings below 0"
  -- check ${flow} "--set=fluid.history={shape: ricker, frequency: 10 kHz}")
# Nothing injected (rate 0): no volume balance to measure, reported as null with the reason, not 0.
hostile_case(fluid_nothing_injected --summary fluid.volume_balance_error=null
  "--summary=fluid.volume_balance_note=\"nothing was injected: no balance to measure\""
  --summary fluid.injected_m2=0.0 -- run ${flow} --out {work}/out --quiet "--set=fluid.rate=0 m^2/s")
hostile_case(injection_nothing_injected --summary fluid.volume_balance_error=null
  "--summary=fluid.volume_balance_note=\"nothing was injected: no balance to measure\""
  -- run ${flow} --out {work}/out --quiet "--set=fluid={type: injection, source: notch, rate: 0 m^2/s}")

# fracture_flow: ranges that rule out absurd values at check, and a bound on the sub-steps.
hostile_case(flow_min_aperture_1m --expect-exit 2
  --expect "--set fluid.min_aperture=1 m: error: 'fluid.min_aperture' = 1 m is out of range \\[1e-9, 0.001\\] m"
  -- check ${flow} "--set=fluid.min_aperture=1 m")
hostile_case(flow_viscosity_1e-30 --expect-exit 2
  --expect "error: 'fluid.viscosity' = 1e-30 Pa s is out of range \\[1e-8, 1e6\\] Pa s"
  -- check ${flow} "--set=fluid.viscosity=1e-30 Pa s")
hostile_case(flow_bulk_modulus_1e30 --expect-exit 2
  --expect "error: 'fluid.fluid_bulk_modulus' = 1e30 Pa is out of range \\(0, 1e14. Pa"
  -- check ${flow} "--set=fluid.fluid_bulk_modulus=1e30 Pa")
# An open fracture ahead of the notch (17 flow cells, 77 sub-steps a step at 1 mPa s): at the
# lowest viscosity allowed it needs 7e6 sub-steps in the first step, past the default bound.
set(open_path "--set=cracks.interfaces.1={group: path, kind: pre_existing, aperture: 0.1 mm}")
hostile_case(flow_substeps_past_default_bound --expect-exit 3
  --expect "numerically unstable: fluid \\(fracture_flow from 'notch'\\): at t = 0 s the flow needs [0-9.e+]+ sub-steps"
  --expect "more than fluid.max_substeps = 100000. the fastest cell is crack element [0-9]+ at \\("
  -- run ${flow} --out {work}/out --quiet ${open_path} "--set=fluid.viscosity=1e-8 Pa s")
hostile_case(flow_substeps_past_given_bound --expect-exit 3
  --expect "the flow needs 7[0-9] sub-steps in one step .* more than fluid.max_substeps = 10. the fastest cell is crack"
  -- run ${flow} --out {work}/out --quiet ${open_path} --set fluid.max_substeps=10)
hostile_case(flow_substeps_within_bound --summary fluid.flow_substeps_max_per_step=77
  -- run ${flow} --out {work}/out --quiet ${open_path} --set fluid.max_substeps=77)

# Unclear or late errors of the fluid block.
hostile_case(fluid_unknown_material --expect-exit 2
  --expect "--set fluid.material=rok: error: fluid.material: no material 'rok' \\(did you mean 'rock'\\?\\). the scene's materials: rock"
  -- check ${flow} --set fluid.material=rok)
hostile_case(fluid_source_without_crack_elements --expect-exit 2
  --expect "small_flow.yaml:19:[0-9]+: error: the edge group 'notch' is in the mesh, but a fluid source needs free edges"
  --expect "its edges lie inside the solid, and no crack element lies along them: list it under cracks.interfaces"
  --absent "did you mean 'notch'"
  -- check ${flow} "--set=cracks.interfaces=[{group: path, kind: bedding, law: {type: mode_I_cohesive, tensile_strength: 14 MPa, G_I: 50 J/m^2}}]")

# A run whose step count passes the limit is refused at check and at run, before the first
# step, with the estimate; --max-steps raises the limit (the longest committed scene has 1.3e5).
hostile_case(check_end_1e6_s --expect-exit 2
  --expect "--set time.end=1e6 s: error: 'time.end' = 1e\\+06 s at a step of 1.45e-07 s \\(time.safety x the stable limit, set by crack element"
  --expect "makes 6.9[0-9]e\\+12 steps, more than the limit of 10000000 \\(with 330 triangles and 20 crack elements, 2.4[0-9]e\\+15 element-steps: about [0-9]+ days on one core"
  --expect "--max-steps N raises the limit"
  -- check ${flow} "--set=time.end=1e6 s")
hostile_case(run_steps_past_limit --expect-exit 2 --nothing-written out --absent "step [0-9]+/"
  --expect "--set time.steps=20000000: error: 'time.steps' = 20000000 is more than the limit of 10000000 steps"
  -- run ${flow} --out {work}/out --set time.steps=20000000)
hostile_case(check_max_steps_raises_limit --expect "6905578808907 steps to t = 1e\\+06 s"
  -- check ${flow} "--set=time.end=1e6 s" --max-steps 10000000000000)
hostile_case(run_max_steps_lowers_limit --expect-exit 2 --nothing-written out
  --expect "'time.end' = 0.0001 s at a step of .* makes 691 steps, more than the limit of 100 "
  -- run ${flow} --out {work}/out --max-steps 100)
hostile_case(max_steps_zero --expect-exit 2 --expect "--max-steps: error: the step limit must be at least 1"
  -- check ${flow} --max-steps 0)

# A sweep checks every variant before the first runs: variant 1's bad value is refused with
# nothing run and nothing written.
hostile_case(sweep_second_variant_bad --expect-exit 2 --nothing-written out
  --expect "second_variant_bad.yaml:5:3: error: variant 1 \\(time.safety = 5\\) of the sweep is not a valid scene"
  --expect "'time.safety' = 5 is out of range" --absent "variant_0 \\("
  -- sweep ${scenes}/second_variant_bad.yaml --out {work}/out)

# Late or unclear errors made early and clear.
set(strip ${PROJECT_SOURCE_DIR}/tests/geophones/scenes/strip_geophones.yaml)
hostile_case(waveform_location_without_geophones --expect-exit 2
  --expect "--set post=\\[{type: waveform_location}\\]: error: post.waveform_location: waveform_location locates events on the geophone traces, but the scene records none: add a geophones monitor"
  -- check ${flow} "--set=post=[{type: waveform_location}]")
hostile_case(waveform_location_without_geophones_run --expect-exit 2 --nothing-written out --absent "step [0-9]+/"
  --expect "error: post.waveform_location: waveform_location locates events on the geophone traces, but the scene records none"
  -- run ${flow} --out {work}/out "--set=post=[{type: waveform_location}]")
hostile_case(waveform_location_with_geophones --expect "strip_geophones.yaml: ok"
  -- check ${strip} "--set=post=[{type: waveform_location}]")
hostile_case(station_not_ascii --expect-exit 2
  --expect "error: geophones: monitors\\[0\\].receivers\\[0\\].station 'Ä1' is not a SEED code: ASCII letters and digits only"
  -- check ${strip} "--set=monitors.0.receivers=[{at: [0.1 m, 0.04 m], station: Ä1}]"
  "--set=monitors.0.line={from: [0.2 m, 0.04 m], to: [0.7 m, 0.04 m], count: 3}")
hostile_case(station_prefix_punctuation --expect-exit 2
  --expect "error: geophones: station_prefix 'G/' is not a SEED code"
  -- check ${strip} --set monitors.0.station_prefix=G/)
hostile_case(mesh_file_is_folder --expect-exit 2
  --expect "--set geometry={file: .}: error: geometry.file '.' \\(.*/scenes/.\\) is a folder, not a mesh file"
  --absent "no such mesh file"
  -- check ${flow} "--set=geometry={file: .}")
hostile_case(mesh_file_missing --expect-exit 2
  --expect "error: geometry.file 'nothere.msh' \\(.*/scenes/nothere.msh\\): no such mesh file"
  -- check ${flow} "--set=geometry={file: nothere.msh}")
# 40 events at coordinates up to 1e308 m: the D-value says the distances overflow (not a fit
# range of NaN); the b-value of the same catalogue is still estimated.
hostile_case(catalog_coordinates_overflow
  --expect "warning: post.d_value \\(d_value\\): D-value: the distances between events overflow \\(coordinates up to 9.96e\\+307 m"
  --absent "nan" --summary post.b_value.population.events=40 --summary post.b_value.n=30
  -- post --catalog ${scenes}/huge_coordinates.csv --out {work}/out)

# A catalogue that is no text (a device, a binary file): reading stops after 1 MiB without a line end.
hostile_case(catalog_dev_zero --expect-exit 2
  --expect "/dev/zero:1:1: error: no line end in 1 MiB of line 1: not a CSV text file .*reading stopped there"
  -- post --catalog /dev/zero --out {work}/out)

# A post entry that fails: exit 1 naming it; summary.json keeps the other entries'.
hostile_case(post_failed_entry_keeps_others --expect-exit 1
  --expect "failing_figure.yaml:3:3: error: post.fmd_figure \\(fmd_figure\\) failed: .*fmd.py failed"
  --expect "crackle: post-processing failed for fmd_figure \\(fmd_figure\\)"
  --summary post.fmd_figure.failed=true --summary post.b_value.population.events=400 --summary post.d_value.population.events=400
  -- post --catalog ${PROJECT_SOURCE_DIR}/tests/seismicity/data/default_columns.csv
  --pipeline ${scenes}/failing_figure.yaml --out {work}/out)

# Memory bounded by input: the geophone records to the end are estimated at check and at run
# before the first step, and refused beyond the limit (--max-memory; default half the machine's).
hostile_case(geophones_every_1e-15_s --expect-exit 2
  --expect "--set monitors.0.every=1e-15 s: error: the run would hold about 32.7 TiB of memory: the model [0-9.]+ KiB, the geophone records of monitors\\[0\\] \\(2.5e\\+11 samples at every = 1e-15 s to t = 0.00025 s, of 1 \\+ 2 x 4 receivers"
  --expect "more than the limit of [0-9.]+ [GT]iB \\(half this machine's physical memory. --max-memory sets another\\)"
  -- check ${strip} "--set=monitors.0.every=1e-15 s")
hostile_case(geophones_every_1e-15_s_run --expect-exit 2 --nothing-written out --absent "step [0-9]+/"
  --expect "error: the run would hold about 32.7 TiB of memory"
  -- run ${strip} --out {work}/out "--set=monitors.0.every=1e-15 s")
hostile_case(geophones_line_count_1e9 --expect-exit 2
  --expect "error: 'monitors\\[0\\].line.count' = 1000000000 \\(1e9\\) is out of range \\[2, 10000\\]"
  -- check ${strip} --set monitors.0.line.count=1000000000)
hostile_case(check_prints_record_memory --expect "memory estimate: [0-9.]+ KiB .*, geophone records 35.6 KiB"
  -- check ${strip})
hostile_case(max_memory_given --expect-exit 2
  --expect "error: the run would hold about [0-9.]+ KiB of memory: the model [0-9.]+ KiB, the geophone records of monitors\\[0\\] .* more than the limit of 100 KiB \\(--max-memory\\)"
  -- check ${strip} --max-memory 100K)
hostile_case(max_memory_not_a_size --expect-exit 2
  --expect "--max-memory 1X: error: the limit is a size above 0"
  -- check ${strip} --max-memory 1X)
# The disk a run will write, estimated at check and before the first step: the field outputs
# (at most one a step), the events if every crack element broke once, the geophone records;
# refused beyond --max-disk or the space free where the run writes.
hostile_case(check_prints_disk_estimate
  --expect "disk estimate: 513 KiB \\(field outputs 500 KiB, 21 of 23.3 KiB. events up to 13.4 KiB\\). [0-9.]+ [KMGT]iB free here"
  -- check ${flow} --set output.enabled=true)
hostile_case(disk_outputs_one_a_step
  --expect "disk estimate: [0-9.]+ MiB \\(field outputs [0-9.]+ MiB, 692 of 23.3 KiB"
  -- check ${flow} --set output.enabled=true "--set=output.every=1e-12 s")
hostile_case(max_disk_given --expect-exit 2
  --expect "small_flow.yaml:20:13: error: the run would write about 500 KiB: the field outputs \\(21 outputs of 23.3 KiB, every 5e-06 s to t = 0.0001 s\\) 500 KiB \\(and the events up to 13.4 KiB, if every crack element broke once\\). more than the limit of 100 KiB \\(--max-disk\\)"
  -- check ${flow} --set output.enabled=true --max-disk 100K)
hostile_case(max_disk_run_refused --expect-exit 2 --nothing-written out --absent "step [0-9]+/"
  --expect "error: the run would write about 500 KiB"
  -- run ${flow} --out {work}/out --set output.enabled=true --max-disk 100K)
hostile_case(max_disk_not_a_size --expect-exit 2
  --expect "--max-disk 5 apples: error: the limit is a size above 0"
  -- check ${flow} "--max-disk=5 apples")

# A sweep of 1e6 variants is refused before any variant is made, with its estimate; a range of
# 1e9 values at its count.
hostile_case(sweep_million_variants --expect-exit 2 --nothing-written out
  --expect "million_variants.yaml:4:3: error: the sweep makes 1e\\+06 variants, more than the limit of 1000 \\(--max-variants raises it\\)"
  --expect "variant 0 alone is [0-9]+ steps, about [0-9.e-]+ s on one core: the sweep about [0-9.]+ (hours|days)"
  -- sweep ${scenes}/million_variants.yaml --out {work}/out)
hostile_case(sweep_billion_values --expect-exit 2 --nothing-written out
  --expect "billion_values.yaml:4:[0-9]+: error: 'time.safety.count' = 1000000000 values: more than the limit of 1000 variants"
  -- sweep ${scenes}/billion_values.yaml --out {work}/out)

# A horizontal-well stage (docs/multicluster.md): a cluster off its well, without perforations,
# with a negative diameter, two at one place, a notch leaving the solid, a height without a well.
set(stage ${PROJECT_SOURCE_DIR}/tests/stage/scenes/two_clusters.yaml)
hostile_case(stage_cluster_off_the_well --expect-exit 2
  --expect "cluster_off_the_well.yaml:12:[0-9]+: error: geometry.wells: cluster 'east' of well 'well' at 5 m is off the well: its path is 8 m long"
  -- check ${PROJECT_SOURCE_DIR}/tests/stage/scenes/cluster_off_the_well.yaml)
hostile_case(stage_zero_perforations --expect-exit 2
  --expect "error: 'geometry.wells\\[0\\].clusters\\[1\\].perforations' = 0 is out of range: must be >= 1"
  -- check ${stage} "--set=geometry.wells.0.clusters.1.perforations=0")
hostile_case(stage_negative_diameter --expect-exit 2
  --expect "error: 'geometry.wells\\[0\\].clusters\\[1\\].diameter' = -1 mm \\(-0.001 m\\) is out of range: must be > 0 m"
  -- check ${stage} "--set=geometry.wells.0.clusters.1.diameter=-1 mm")
hostile_case(stage_two_clusters_at_one_place --expect-exit 2
  --expect "error: geometry.wells: cluster 'east' of well 'well' is 0 m from cluster 'west', closer than the element size"
  -- check ${stage} "--set=geometry.wells.0.clusters.1.at=-2 m")
hostile_case(stage_notch_leaves_the_domain --expect-exit 2
  --expect "error: geometry.wells: cluster 'east' of well 'well': the notch leaves the domain"
  -- check ${stage} "--set=geometry.wells.0.clusters.1.length=20 m")
hostile_case(stage_height_without_a_well --expect-exit 2
  --expect "error: fluid.height is for a well source \\(geometry.wells\\), and 'notch' is no well with clusters"
  -- check ${flow} "--set=fluid.height=20 m")
hostile_case(stage_filter_names_no_cluster --expect-exit 2
  --expect "error: post.b_x.filter.cluster: no perforation cluster 'wset' \\(did you mean 'west'\\?\\). clusters \\(geometry.wells\\) and none: none, west, east"
  -- check ${stage} "--set=post=[{name: b_x, type: b_value, events: raw, filter: {cluster: [wset]}}]")
# A linear in-situ stress that would need a body force is refused at check with the divergence.
hostile_case(in_situ_stress_gradient_not_in_equilibrium --expect-exit 2
  --expect "error: in_situ_stress: this stress is not in equilibrium without a body force: d sigma_xx/dx \\+ d sigma_xy/dy = 250000 Pa/m"
  -- check ${stage} "--set=loads.0.gradient_xx=[0.25 MPa/m, 0]")
