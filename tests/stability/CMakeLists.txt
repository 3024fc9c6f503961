# The stability suite: hard but legitimate scenes run to their end through the
# `crackle run` CLI with no NaN, no inverted triangle and a bounded energy residual, and the
# same scenes pushed past their limit stopped by a guard (exit 3) that names the cause.
crackle_add_test(test_stability test_gravity.cpp test_rotation.cpp)
foreach(plugin crackle_elastic crackle_loads crackle_fracture crackle_contact)
  add_dependencies(test_stability ${plugin})
endforeach()

# stability_cli(NAME SCENE [ARGS...]): run_case.py on SCENE (tests/stability/scenes unless a
# path is given) with ARGS (--set, --expect-exit, --expect, ...), into tests/stability/NAME.
set(stability_scenes ${CMAKE_CURRENT_SOURCE_DIR}/scenes)
function(stability_cli name scene)
  if(NOT IS_ABSOLUTE ${scene})
    set(scene ${stability_scenes}/${scene})
  endif()
  add_test(NAME ${name} COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/run_case.py $<TARGET_FILE:crackle>
    ${scene} ${PROJECT_BINARY_DIR}/tests/stability/${name} ${ARGN})
  set_tests_properties(${name} PROPERTIES ENVIRONMENT "CRACKLE_PLUGIN_PATH=;OMP_NUM_THREADS=1")
endfunction()
# The energy balance with complete accounting (the crack laws keep their work): measured residuals
# 2e-5 to 3.5e-3 (docs/stability.md), 1.3-1.5e-2 with damping 100-1000, where the bar's driven
# ends move against strongly viscous neighbours (the constraint's share of E(n)'s half-step
# pairing, second order in dt and not measured, is largest there).
set(unstable "numerically unstable: ")

# Steel (200 GPa) cased in soft rock (5 GPa) under injection; past its limit (an in-situ stress
# of 5 GPa, as stiff as the rock) the cavity collapses and the fluid's guard stops the run.
stability_cli(stability_casing_injection casing_injection.yaml --set=cracks.law.track_work=true --max-residual 1e-3)
stability_cli(stability_casing_injection_past_limit casing_injection.yaml "--set=loads.0.xx=-5 GPa"
  "--set=loads.0.yy=-5 GPa" --expect-exit 3
  --expect "${unstable}contact: [0-9]+ node\\(s\\) went through a face at step [0-9]+")
# A mesh graded 1:100 from a pressurised borehole; past its limit (100 GPa on the wall) the
# smallest elements invert.
stability_cli(stability_graded_borehole graded_borehole.yaml --max-residual 1e-3)
stability_cli(stability_graded_borehole_past_limit graded_borehole.yaml "--set=loads.0.pressure=100 GPa"
  --expect-exit 3 --expect "${unstable}[0-9]+ triangle\\(s\\) inverted \\(J <= 0\\) at step [0-9]+")
# The automatic step at safety 1.0 for 10^5 undamped steps: the energy stays that of the start
# (at most 0.5 rho A v^2 = 0.54 J/m: the moving half's kinetic energy is less). A step above the
# stable limit cannot be given: the scene is refused, naming the limit and what sets it.
stability_cli(stability_auto_step_safety_1 auto_step.yaml --max-final-energy 0.54 --set=cracks.law.track_work=true --max-residual 1e-3)
stability_cli(stability_auto_step_past_limit auto_step.yaml --set=time.dt=3e-7 --expect-exit 2
  --expect "time step 3e-07 s exceeds the stable limit [0-9.e-]+ s set by crack element")
# Damping over its range (the step falls as 1/xi when heavily damped: the stiffest case runs a
# tenth of the time).
foreach(xi 0 0.1 1 10 100)
  stability_cli(stability_damping_${xi} damped_bar.yaml --set=materials.rock.damping=${xi} --set=cracks.law.track_work=true --max-residual 0.03)
endforeach()
stability_cli(stability_damping_1000 damped_bar.yaml --set=materials.rock.damping=1000 "--set=time.end=6 us" --set=cracks.law.track_work=true
  --max-residual 0.03)
# Injection at ten times the tensile strength (pressure control: no volume balance, null on purpose).
stability_cli(stability_injection_10ft injection_10ft.yaml --allow-null summary.fluid.volume_balance_error --set=cracks.law.track_work=true
  --max-residual 0.01)
stability_cli(stability_gravity_settling gravity_settling.yaml --set=cracks.law.track_work=true --max-residual 0.005)
stability_cli(stability_slivers slivers.yaml --set=cracks.law.track_work=true --max-residual 1e-3)
# Two blocks colliding at 100 m/s across a joint, with contact.
set(collision ${PROJECT_SOURCE_DIR}/configs/verification/two_blocks_collision.yaml)
stability_cli(stability_collision_100 ${collision} "--set=loads.0.vx=100 m/s" "--set=time.end=60 us"
  --set=output.enabled=true --set=post=[])
# Known failures (docs/stability.md, "Findings"): at 1000 m/s the left block passes through the
# right one (the overlap outgrows contact's max_depth and is then ignored) and the run ends with
# exit 0; no guard stops it.
stability_cli(stability_collision_1000_past_limit ${collision} "--set=loads.0.vx=1000 m/s" "--set=time.end=60 us"
  --set=post=[] --expect-exit 3 --expect "${unstable}contact: [0-9]+ node\\(s\\) went through a face at step [0-9]+")
# Two crossing sets of closed pre-existing fractures at 60 and -30 degrees, nothing loaded and
# no gravity: a block at rest stays at rest (overlaps of the reference mesh at the junctions, in
# a crossing set's end ramps, did 0.03 J/m of work in one step before contact took them as the
# pairs' start overlaps).
stability_cli(stability_fractures_at_rest_stay_at_rest gravity_settling.yaml "--set=loads.0.g=[0, 0]"
  --set=geometry.fracture_sets.0.orientation=60 --set=geometry.fracture_sets.1.orientation=-30
  "--set=time.end=20 us" --max-final-energy 1e-12)

# The Brazilian disc through its failure with contact between the broken faces: the automatic
# step starts from the crack elements (no face exists) and shrinks as 143 elements break and
# their faces join contact; the energy balance stays closed (measured 3.2e-3).
stability_cli(stability_brazilian_disc_contact_after_failure ${PROJECT_SOURCE_DIR}/configs/verification/brazilian_disc.yaml
  "--set=contact={type: penalty_contact}" --set=cracks.law.track_work=true --set=post=[] --set=output.enabled=true
  "--set=output.every=0.05 ms" --max-residual 1e-2 --min-area-ratio 0.99)
