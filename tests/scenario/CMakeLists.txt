# Tests of the simulation host (label scenario): scenario parsing, the ideal engine's impacts, the host loop,
# and scenarios run through stride-sim with checks on summary.json.
#
# Long scenario runs carry the label scenario_full and are registered only with -DSTRIDE_SCENARIO_FULL=ON,
# so the default `ctest` never runs them:
#   cmake -B build -DSTRIDE_SCENARIO_FULL=ON && ctest --test-dir build -L scenario_full
if(NOT TARGET stride_sim_host)
  return()
endif()
option(STRIDE_SCENARIO_FULL "Register the full-length scenario runs (label scenario_full)" OFF)

add_executable(test_sim_scenario test_scenario_parse.cpp test_scenario_obstacles.cpp test_impact.cpp test_host.cpp
  test_overrides.cpp test_recovery.cpp test_perturbed_sensing.cpp test_trackers.cpp)
# The recovery monitor, the trackers and the polygon helpers are the host's own (sim/host/src), tested directly.
target_include_directories(test_sim_scenario PRIVATE ${PROJECT_SOURCE_DIR}/sim/host/src)
target_link_libraries(test_sim_scenario PRIVATE stride_sim_host stride_log stride_model stride_test_scratch stride_compile_options GTest::gtest_main)
target_compile_definitions(test_sim_scenario PRIVATE
  STRIDE_SCENARIO_DIR="${PROJECT_SOURCE_DIR}/configs/scenarios"
  STRIDE_CONFIG_DIR="${PROJECT_SOURCE_DIR}/configs"
  STRIDE_FIXTURE_DIR="${CMAKE_CURRENT_SOURCE_DIR}/fixtures"
  STRIDE_HRP2_URDF="${PROJECT_SOURCE_DIR}/robots/hrp2/hrp2.urdf")
# The toy standing hierarchy's plugin (fixtures/hrp2_stand_pd.xml): a test tool, not installed.
stride_add_plugin(stride_sim_toys SOURCES toys/stand_toys.cpp NO_INSTALL)
add_dependencies(test_sim_scenario stride_sim_toys)
# The walking determinism test loads the walking hierarchy's plugin libraries.
foreach(lib stride_walking stride_wholebody)
  if(TARGET ${lib})
    add_dependencies(test_sim_scenario ${lib})
  endif()
endforeach()
gtest_discover_tests(test_sim_scenario PROPERTIES LABELS scenario DISCOVERY_TIMEOUT 60)
# The ground fault (--fault no_ground): its option, the ODE engine's hole, its errors; `ctest -R fault`.
add_executable(test_sim_ground_fault test_ground_fault.cpp)
target_link_libraries(test_sim_ground_fault PRIVATE stride_sim_host stride_model stride_compile_options GTest::gtest_main)
target_compile_definitions(test_sim_ground_fault PRIVATE STRIDE_HRP2_URDF="${PROJECT_SOURCE_DIR}/robots/hrp2/hrp2.urdf")
gtest_discover_tests(test_sim_ground_fault TEST_PREFIX "scenario_fault." PROPERTIES LABELS scenario DISCOVERY_TIMEOUT 60)

# stride_scenario_test(NAME <test> SCENARIO <file in configs/scenarios> [ENGINE ode|ideal] [DURATION s]
#                      [PERIOD s] [HIERARCHY <file in configs>] [ARGS stride-sim options ...] [FULL]
#                      CHECKS "key<op>value" ...)
# Runs stride-sim on the scenario (shortened by DURATION; with HIERARCHY instead of the scenario's own
# hierarchy file) and checks summary.json. FULL: label scenario_full, registered only with
# STRIDE_SCENARIO_FULL. A scenario whose hierarchy file does not exist yet is not registered (the walking
# hierarchies land with the walking plugins).
function(stride_scenario_test)
  cmake_parse_arguments(ARG "FULL;LOG_COMPLETE" "NAME;SCENARIO;ENGINE;DURATION;PERIOD;HIERARCHY;EXIT" "CHECKS;ARGS" ${ARGN})
  if(ARG_FULL AND NOT STRIDE_SCENARIO_FULL)
    return()
  endif()
  set(file ${PROJECT_SOURCE_DIR}/configs/scenarios/${ARG_SCENARIO})
  set(override "")
  set(hierarchy "")
  if(ARG_HIERARCHY)
    get_filename_component(override ${ARG_HIERARCHY} ABSOLUTE BASE_DIR ${PROJECT_SOURCE_DIR}/configs)
    set(hierarchy ${override})
  else()
    file(READ ${file} text)
    if(text MATCHES "hierarchy=\"([^\"]+)\"")
      get_filename_component(hierarchy ${CMAKE_MATCH_1} ABSOLUTE BASE_DIR ${PROJECT_SOURCE_DIR}/configs/scenarios)
    endif()
  endif()
  if(hierarchy AND NOT EXISTS ${hierarchy})
    message(STATUS "scenario test ${ARG_NAME}: ${hierarchy} does not exist yet; not registered")
    return()
  endif()
  add_test(NAME ${ARG_NAME}
    COMMAND ${CMAKE_COMMAND}
      -DSTRIDE_SIM=$<TARGET_FILE:stride-sim> -DSTRIDE_LOG=$<TARGET_FILE:stride-log>
      -DSCENARIO=${file}
      -DOUT=${CMAKE_CURRENT_BINARY_DIR}/out/${ARG_NAME}
      -DENGINE=${ARG_ENGINE} -DDURATION=${ARG_DURATION} -DPERIOD=${ARG_PERIOD} -DHIERARCHY=${override}
      "-DCHECKS=${ARG_CHECKS}" "-DEXTRA=${ARG_ARGS}" -DEXIT=${ARG_EXIT} -DLOG_COMPLETE=${ARG_LOG_COMPLETE}
      -P ${CMAKE_CURRENT_FUNCTION_LIST_DIR}/run_scenario.cmake)
  if(ARG_FULL)
    set_tests_properties(${ARG_NAME} PROPERTIES LABELS scenario_full TIMEOUT 3600)
  else()
    set_tests_properties(${ARG_NAME} PROPERTIES LABELS scenario TIMEOUT 300)
  endif()
endfunction()

# Standing on the whole-body hierarchy (configs/hrp2_stand.xml), both engines, through the command line.
stride_scenario_test(NAME scenario_stand_ideal SCENARIO stand.xml ENGINE ideal
  CHECKS "fell=false" "steps_taken==0" "cycles==600" "pushes.0.complete=true" "cop_inside_support_ratio>=0.99"
         "feet_drift_m<0.001")
stride_scenario_test(NAME scenario_stand_ode_1ms SCENARIO stand.xml ENGINE ode DURATION 0.5 PERIOD 0.001
  CHECKS "fell=false" "cycles==500" "cop_inside_support_ratio>=0.99")
stride_scenario_test(NAME scenario_stand_ode_full SCENARIO stand.xml ENGINE ode FULL
  CHECKS "fell=false" "pushes.0.complete=true" "cop_inside_support_ratio>=0.99")

# The paper's experiments on the ideal engine (perfect model, the paper's own simulation; registered once
# configs/hrp2_walking.xml exists). An ideal run takes ~1 s for 15 s simulated, so the default set runs
# them at (nearly) full length; the checks below are the issue's thresholds, never loosened.
# reach to 4.6 s (the last cycle, 4.595 s, is before the first target move): the target (1.2, -0.85) is out
# of reach, so the robot must walk (> 4 touch-downs), and the hand must be within 3 cm of it before it moves.
stride_scenario_test(NAME scenario_reach_ideal_short SCENARIO reach.xml ENGINE ideal DURATION 4.6
  CHECKS "fell=false" "steps_taken>4" "final_hand_error_m<0.03" "targets.0.error_at_end_m<0.03"
         "cop_inside_support_ratio>=0.99" "violated_cycles.whole_body==0")
# reach_push to 8.5 s, both pushes (+15 N s along y at 2.5 s, -15 N s along x at 7 s) and the landings that
# answer them (7.5 s for the second): no fall, and each swing foot lands >= 3 cm from where the plan put
# that same step just before the push (docs/sim.md, landing shift).
# Both pushes come while the left foot swings (the schedule starts at 0.2 s): the landing that answers each
# is the left foot's.
stride_scenario_test(NAME scenario_reach_push_ideal_short SCENARIO reach_push.xml ENGINE ideal DURATION 8.5
  CHECKS "fell=false" "pushes.0.complete=true" "pushes.1.complete=true" "pushes.0.landing_shift_m>=0.03"
         "pushes.1.landing_shift_m>=0.03" "pushes.0.landing.foot=l_sole" "pushes.1.landing.foot=l_sole"
         "steps_taken>4" "cop_inside_support_ratio>=0.99" "violated_cycles.whole_body==0")
# Every default run also checks that the whole-body level (dynamics, contacts, couplings) is met in every
# cycle: a cycle where it is not is a physically inconsistent command, even when the solver reports Solved.
# walk_in_place, the whole 10 s: no fall, keeps stepping, CoP inside the support, feet and base drift below
# 5 cm (docs/sim.md: where the feet last stood; the base averaged over the last gait cycle).
stride_scenario_test(NAME scenario_walk_in_place_ideal SCENARIO walk_in_place.xml ENGINE ideal
  CHECKS "fell=false" "steps_taken>4" "feet_drift_m<0.05" "base_drift_m<0.05" "cop_inside_support_ratio>=0.99"
         "violated_cycles.whole_body==0")

# Standing still means standing still: 60 s of walking in place (its footstep anchor on) on both engines
# (ODE: ~16 s of wall clock). The feet where they last stood, the CoM over the last gait cycle: within 2 cm
# of where they started (25 cm without the anchor; docs/balance.md, "Standing still").
foreach(engine ideal ode)
  stride_scenario_test(NAME scenario_walk_in_place_60s_${engine} SCENARIO walk_in_place.xml ENGINE ${engine}
    DURATION 60
    CHECKS "fell=false" "steps_taken>70" "feet_drift_m<0.02" "com_drift_m<0.02" "cop_inside_support_ratio>=0.99"
           "violated_cycles.whole_body==0")
endforeach()

# Steps on demand (configs/hrp2_walking_on_demand.xml, docs/balance.md "Steps on demand"): standing 60 s
# takes no step and holds its place; pushed forward by 16 N s (beyond the 13.8 N s standing holds) it
# steps, stands again and, with the footstep anchor of walk_in_place.xml, comes back within 5 cm.
foreach(engine ideal ode)
  stride_scenario_test(NAME scenario_stand_on_demand_60s_${engine} SCENARIO walk_in_place.xml ENGINE ${engine}
    HIERARCHY hrp2_walking_on_demand.xml DURATION 60
    CHECKS "fell=false" "steps_taken==0" "com_drift_m<0.02" "cop_inside_support_ratio>=0.99"
           "violated_cycles.whole_body==0")
endforeach()
# The whole-body level is met in every cycle on the ideal engine; on ODE it is not in 5 cycles (around the
# lift-off that follows the demand and mid-swing), a known defect left open (docs/balance.md).
# The 16 N s impact sets the chest pitch at 13 rad/s, 6 x its URDF velocity (2.2 rad/s). With the joint
# velocity limits (on by default) the bounds level then pins its acceleration at a_max to brake it, and in
# that one cycle (3.005 s) the whole-body level cannot be met (|v|^2 = 3.6e-3): the velocity limit outranks
# the contacts. So the whole-body check is run without the velocity limits, and the second run records the
# cost of having them (docs/reliability.md, "Safety limits").
stride_scenario_test(NAME scenario_stand_on_demand_push_ideal SCENARIO walk_in_place.xml ENGINE ideal
  HIERARCHY hrp2_walking_on_demand.xml DURATION 10
  ARGS --push 3.0,torso,16,0,0,0.001 --set joint_limits.velocity_limits=false
  CHECKS "fell=false" "steps_taken>=2" "steps_taken<=5" "com_drift_m<0.05" "violated_cycles.whole_body==0")
stride_scenario_test(NAME scenario_stand_on_demand_push_velocity_limits_ideal SCENARIO walk_in_place.xml ENGINE ideal
  HIERARCHY hrp2_walking_on_demand.xml DURATION 10 ARGS --push 3.0,torso,16,0,0,0.001
  CHECKS "fell=false" "steps_taken>=2" "steps_taken<=5" "com_drift_m<0.05" "violated_cycles.whole_body<=1"
         "joint_velocity.joint=CHEST_JOINT1")
stride_scenario_test(NAME scenario_stand_on_demand_push_ode SCENARIO walk_in_place.xml ENGINE ode
  HIERARCHY hrp2_walking_on_demand.xml DURATION 10 ARGS --push 3.0,torso,16,0,0,0.001
  CHECKS "fell=false" "steps_taken>=2" "steps_taken<=5" "com_drift_m<0.05")

# The push-recovery set-up (configs/hrp2_walking_push_recovery.xml: wider landing regions, adaptive timing,
# joint accelerations clipped at 200 rad/s²; docs/balance.md) against the shipped hierarchy, on a cell of the
# ideal coarse map between their limits: a 20 N s forward impulse on the torso 0.15 s into a swing. The shipped
# hierarchy holds 17.5 there (the torso tilts past 30° 0.08 s after 20), the extended one 22.5.
stride_scenario_test(NAME scenario_push_recovery_forward_ideal SCENARIO walk_in_place.xml ENGINE ideal
  HIERARCHY hrp2_walking_push_recovery.xml DURATION 7 ARGS --push 2.35,torso,20,0,0,0.001
  CHECKS "fell=false" "steps_taken>4" "cop_inside_support_ratio>=0.99")
stride_scenario_test(NAME scenario_push_recovery_forward_shipped_ideal SCENARIO walk_in_place.xml ENGINE ideal
  DURATION 7 ARGS --push 2.35,torso,20,0,0,0.001
  CHECKS "fell=true" "fall_reason=torso_tilt" "fall_time_s<2.5")

# The estimated external force (configs/hrp2_walking_push_recovery_force.xml; docs/balance.md, "A push that
# lasts") against the push-recovery set-up without it, on a cell of the ideal coarse map between their limits:
# 30 N s along +y over 0.3 s on the torso 0.55 s into a left swing, where the limit is 23.75 N s without the
# estimate and 43.75 with it.
stride_scenario_test(NAME scenario_push_recovery_force_pulse_ideal SCENARIO walk_in_place.xml ENGINE ideal
  HIERARCHY hrp2_walking_push_recovery_force.xml DURATION 8 ARGS --push 2.55,torso,0,30,0,0.3
  CHECKS "fell=false" "steps_taken>4" "cop_inside_support_ratio>=0.99")
stride_scenario_test(NAME scenario_push_recovery_force_pulse_unestimated_ideal SCENARIO walk_in_place.xml
  ENGINE ideal HIERARCHY hrp2_walking_push_recovery.xml DURATION 8 ARGS --push 2.55,torso,0,30,0,0.3
  CHECKS "fell=true" "fall_reason=torso_tilt")

# The paper's own 3-level hierarchy (configs/hrp2_walking_3level.xml: the same terms on the paper's
# levels, bounds as general rows among the dynamics) drives Test 2 and walking in place, whole runs, on both
# engines (ODE: ~5 s of wall clock each). Its degenerate first level made the solver cycle (docs/hqp-solver.md,
# "Degenerate problems"); so beyond the runs' own checks (those of the 5-level file's full runs), every cycle
# must end Solved, with no row held with a wrong sign by the anti-cycling rule and the constraint level met.
set(solver_clean "solver_status.IterationLimit==0" "solver_status.TimeLimit==0" "status.fallback==0"
    "status.degraded==0" "held_wrong_sign_cycles==0")
foreach(engine ideal ode)
  stride_scenario_test(NAME scenario_reach_push_3level_${engine} SCENARIO reach_push.xml ENGINE ${engine}
    HIERARCHY hrp2_walking_3level.xml
    CHECKS "fell=false" "cop_inside_support_ratio>=0.99" "pushes.0.complete=true" "pushes.1.complete=true"
           "pushes.0.landing_shift_m>=0.03" "pushes.1.landing_shift_m>=0.03" "steps_taken>4" ${solver_clean}
           "violated_cycles.constraints==0")
  stride_scenario_test(NAME scenario_walk_in_place_3level_${engine} SCENARIO walk_in_place.xml ENGINE ${engine}
    HIERARCHY hrp2_walking_3level.xml
    CHECKS "fell=false" "steps_taken>4" "feet_drift_m<0.05" "cop_inside_support_ratio>=0.99" ${solver_clean}
           "violated_cycles.constraints==0")
endforeach()

# Test 2 with the solver's work bounded (40 active-set changes per cycle, tests/scenario/fixtures/
# hrp2_walking_cap40.xml; the pushes take up to 143 unbounded): the cap binds, and the cycles after it
# continue from the working set reached instead of restarting cold, so both pushes are caught.
foreach(engine ideal ode)
  add_test(NAME scenario_reach_push_cap40_${engine}
    COMMAND ${CMAKE_COMMAND}
      -DSTRIDE_SIM=$<TARGET_FILE:stride-sim> -DSCENARIO=${PROJECT_SOURCE_DIR}/configs/scenarios/reach_push.xml
      -DOUT=${CMAKE_CURRENT_BINARY_DIR}/out/scenario_reach_push_cap40_${engine} -DENGINE=${engine}
      -DHIERARCHY=${CMAKE_CURRENT_SOURCE_DIR}/fixtures/hrp2_walking_cap40.xml
      "-DCHECKS=fell=false;pushes.0.complete=true;pushes.1.complete=true;steps_taken>4;iterations.max<=40;solver_status.IterationLimit>0"
      -P ${CMAKE_CURRENT_SOURCE_DIR}/run_scenario.cmake)
  set_tests_properties(scenario_reach_push_cap40_${engine} PROPERTIES LABELS scenario TIMEOUT 300)
endforeach()

# Reaching behind a pole (configs/scenarios/reach_around_obstacle.xml), the whole 10 s on both engines (ODE:
# ~5 s of wall clock): no fall, the simulated geometry keeps the 3 cm margin from the pole in every cycle
# (measured on the ODE geometry for ode), no contact with it, the hand reaches the target behind it.
stride_scenario_test(NAME scenario_reach_around_obstacle_ideal SCENARIO reach_around_obstacle.xml ENGINE ideal
  CHECKS "fell=false" "min_obstacle_distance_m>=0.03" "final_hand_error_m<0.03" "cop_inside_support_ratio>=0.99"
         "violated_cycles.whole_body==0" "violated_cycles.collision==0")
stride_scenario_test(NAME scenario_reach_around_obstacle_ode SCENARIO reach_around_obstacle.xml ENGINE ode
  CHECKS "fell=false" "min_obstacle_distance_m>=0.03" "obstacle_contact_count==0" "final_hand_error_m<0.03")

# Full runs with every check of the issue (label scenario_full, -DSTRIDE_SCENARIO_FULL=ON). Test 1: the hand
# within 3 cm of each target it can reach before the target moves (target 1 at 4.6 s, target 4 at 15 s;
# targets 2 and 3 move while the robot is still walking toward them, 1.65 s and 1.75 s after they appear).
stride_scenario_test(NAME scenario_reach_ideal_full SCENARIO reach.xml ENGINE ideal FULL
  CHECKS "fell=false" "final_hand_error_m<0.03" "targets.0.error_at_end_m<0.03" "targets.3.error_at_end_m<0.03"
         "steps_taken>4" "cop_inside_support_ratio>=0.99")
stride_scenario_test(NAME scenario_reach_push_ideal_full SCENARIO reach_push.xml ENGINE ideal FULL
  CHECKS "fell=false" "cop_inside_support_ratio>=0.99" "pushes.0.complete=true" "pushes.1.complete=true"
         "pushes.0.landing_shift_m>=0.03" "pushes.1.landing_shift_m>=0.03" "final_hand_error_m<0.03"
         "targets.0.error_at_end_m<0.03" "targets.3.error_at_end_m<0.03" "steps_taken>4")
stride_scenario_test(NAME scenario_walk_in_place_ideal_full SCENARIO walk_in_place.xml ENGINE ideal FULL
  CHECKS "fell=false" "steps_taken>4" "feet_drift_m<0.05" "base_drift_m<0.05" "cop_inside_support_ratio>=0.99")

# The same on ODE (its stability is worked on separately).
stride_scenario_test(NAME scenario_reach_full SCENARIO reach.xml ENGINE ode FULL
  CHECKS "fell=false" "final_hand_error_m<0.03" "steps_taken>4")
stride_scenario_test(NAME scenario_reach_push_full SCENARIO reach_push.xml ENGINE ode FULL
  CHECKS "fell=false" "cop_inside_support_ratio>=0.99" "pushes.0.complete=true" "pushes.1.complete=true"
         "pushes.0.landing_shift_m>=0.03" "pushes.1.landing_shift_m>=0.03")
# The pushes as 150 N x 0.1 s force pulses instead of single-step impulses: the robot must stay up, but push 1
# is answered mostly by the step after the landing (0.9 cm landing shift, docs/push-recovery-ode.md), so
# only push 2's landing is required to move.
stride_scenario_test(NAME scenario_reach_push_pulse_full SCENARIO reach_push_pulse.xml ENGINE ode FULL
  CHECKS "fell=false" "cop_inside_support_ratio>=0.99" "pushes.0.complete=true" "pushes.1.complete=true"
         "pushes.1.landing_shift_m>=0.03")
stride_scenario_test(NAME scenario_walk_in_place_full SCENARIO walk_in_place.xml ENGINE ode FULL
  CHECKS "fell=false" "steps_taken>4" "feet_drift_m<0.05")

# The command line's changes of a scenario (docs/sim.md, "Command line"), as the sweeps use them, and the
# strict survival of a push: walking in place, one torso push from the side.
# A 0.1 s, 8 N·s pulse in mid-swing is survived: the run lasts 4 s past it and the robot settles again.
stride_scenario_test(NAME scenario_push_option_survived SCENARIO walk_in_place.xml ENGINE ideal DURATION 7.5
  ARGS --push 2.5,torso,0,8,0,0.1
  CHECKS "fell=false" "survived=true" "recovery.settled=true" "pushes.0.complete=true" "pushes.0.duration_s==0.1"
         "pushes.0.delivered_Ns.1>7.999" "recovery.settle_time_s>=2.6" "recovery.max_capture_point_error_m<0.05")
# The same push in a run that ends 2.5 s after it: no fall, but not long enough to count as survived.
stride_scenario_test(NAME scenario_push_option_too_short SCENARIO walk_in_place.xml ENGINE ideal DURATION 5
  ARGS --push 2.5,torso,0,8,0,0.1
  CHECKS "fell=false" "survived=false")
# 25 N·s sideways: a fall, never settled.
stride_scenario_test(NAME scenario_push_option_fall SCENARIO walk_in_place.xml ENGINE ideal DURATION 7.5
  ARGS --push 2.9,torso,0,25,0,0.1
  CHECKS "fell=true" "survived=false" "recovery.settled=false")
# --set comes after the file's own t = 0 entries: a schedule that starts at 100 s never steps.
stride_scenario_test(NAME scenario_set_option_overrides_the_file SCENARIO walk_in_place.xml ENGINE ideal DURATION 3
  ARGS --set schedule.start_time=100
  CHECKS "fell=false" "steps_taken==0" "survived=true")
# A perturbed ODE robot (masses, CoMs, friction, sensing noise, one period of latency) still stands.
stride_scenario_test(NAME scenario_perturbed_ode_stands SCENARIO stand.xml ENGINE ode DURATION 1.0
  ARGS --perturb mass=0.05 --perturb com=0.005 --perturb friction=0.8 --perturb q_noise=0.0005
       --perturb v_noise=0.005 --perturb latency=1 --perturb seed=3
  CHECKS "fell=false" "perturbation.mass==0.05" "perturbation.friction==0.8" "perturbation.latency_periods==1"
         "perturbation.seed==3")

# Faults injected at run time (docs/reliability.md, "Faults injected at run time"), HRP-2 standing on the
# ideal engine (one on ODE): each fault's defined outcome in summary.json (status and solver counts), no
# fall, every command finite and within the URDF's efforts (command.max_torque_ratio <= 1), and a log row
# for every cycle (LOG_COMPLETE).
set(fault_safe "fell=false" "command.non_finite_cycles==0" "command.max_torque_ratio<=1")
# NaN / Inf in the state handed to the controller (one joint's q as read): refused, Fallback while it lasts.
stride_scenario_test(NAME scenario_fault_state_nan_ideal SCENARIO stand.xml ENGINE ideal DURATION 2 LOG_COMPLETE
  ARGS --fault state_nan@0.5+0.1
  CHECKS ${fault_safe} "cycles==400" "status.fallback==20" "solver_status.InvalidInput==20" "status.solved==380")
stride_scenario_test(NAME scenario_fault_state_inf_ode SCENARIO stand.xml ENGINE ode DURATION 1 LOG_COMPLETE
  ARGS --fault state_inf@0.3+0.05,RLEG_JOINT3
  CHECKS ${fault_safe} "cycles==200" "status.fallback==10" "solver_status.InvalidInput==10" "status.solved==190")
# A stuck and a noisy reading of the right knee from 0.5 s to the end: not detectable by the controller,
# every cycle Solved, the robot still stands.
stride_scenario_test(NAME scenario_fault_stuck_joint_ideal SCENARIO stand.xml ENGINE ideal LOG_COMPLETE
  ARGS --fault stuck@0.5,RLEG_JOINT3
  CHECKS ${fault_safe} "cycles==600" "status.solved==600")
stride_scenario_test(NAME scenario_fault_noisy_joint_ideal SCENARIO stand.xml ENGINE ideal LOG_COMPLETE
  ARGS --fault noisy@0.5,RLEG_JOINT3,0.01,0.1
  CHECKS ${fault_safe} "cycles==600" "status.solved==600")
# The solver at its cap (one active-set change per solve): it binds where the working set must change
# (around the push at 2 s); those cycles are Degraded or fall back, never an unchecked point.
stride_scenario_test(NAME scenario_fault_solver_cap_ideal SCENARIO stand.xml ENGINE ideal LOG_COMPLETE
  HIERARCHY ${CMAKE_CURRENT_SOURCE_DIR}/fixtures/hrp2_stand_cap1.xml
  CHECKS ${fault_safe} "cycles==600" "solver_status.IterationLimit>0" "iterations.max<=1" "pushes.0.complete=true")
# A contact the controller assumes but the engine does not have: a hole under the right sole on ODE
# (--fault no_ground). contact_wrenches' check flags the right sole at 1.010 s (its corners move faster than
# 0.2 m/s for 2 cycles); the host counts it (summary contact_mismatch). A 5 ms hole: the robot keeps
# standing. A hole to the end: the shank touches the ground at ≈ 1.1 s, a fall, and the run stops there
# (exit 0). Either way every command is finite and within the efforts, and the log is complete.
set(no_ground_detected "contact_mismatch.first_contact=contacts.right_sole_missing"
    "contact_mismatch.first_time_s>=1.005" "contact_mismatch.first_time_s<=1.02" "faults.0.kind=no_ground"
    "faults.0.frame=r_sole")
stride_scenario_test(NAME scenario_fault_no_ground_short_ode SCENARIO stand.xml ENGINE ode DURATION 1.5 LOG_COMPLETE
  ARGS --fault no_ground@1+0.005,r_sole
  CHECKS ${fault_safe} ${no_ground_detected} "cycles==300" "faults.0.duration_s==0.005")
stride_scenario_test(NAME scenario_fault_no_ground_long_ode SCENARIO stand.xml ENGINE ode DURATION 2 LOG_COMPLETE
  ARGS --fault no_ground@1,r_sole
  CHECKS "fell=true" "fall_reason=non_foot_contact" "fall_time_s>1.01" "fall_time_s<1.2" "command.non_finite_cycles==0"
         "command.max_torque_ratio<=1" ${no_ground_detected})
# Walking in place: a 5 ms hole under the left sole in its single support (3.1 s): flagged at 3.110 s, the
# robot walks on.
stride_scenario_test(NAME scenario_fault_no_ground_walking_ode SCENARIO walk_in_place.xml ENGINE ode DURATION 4
  LOG_COMPLETE ARGS --fault no_ground@3.1+0.005,l_sole
  CHECKS ${fault_safe} "contact_mismatch.first_contact=contacts.left_sole_missing"
         "contact_mismatch.first_time_s>=3.105" "contact_mismatch.first_time_s<=3.12" "cycles==800")
# The fault terms (library stride_faults) on cycles 100-109 (0.5-0.545 s): Fallback on those cycles only,
# Solved again after; an infinite bound is legitimate (Solved); a slow term is marked over the cycle budget.
set(fault_hierarchy ${CMAKE_CURRENT_SOURCE_DIR}/fixtures/hrp2_stand_faults.xml)
foreach(fault throw nan_coefficient inf_coefficient nan_bound too_many_rows)
  stride_scenario_test(NAME scenario_fault_plugin_${fault}_ideal SCENARIO stand.xml ENGINE ideal DURATION 2
    LOG_COMPLETE HIERARCHY ${fault_hierarchy}
    ARGS --set fault.fault=${fault} --set fault.from=100 --set fault.cycles=10
    CHECKS ${fault_safe} "cycles==400" "status.fallback==10" "solver_status.InvalidInput==10" "status.solved==390")
endforeach()
# A block of the wrong size written into a term's rows: refused in this Release build too, each such cycle
# falls back and summary.json gives the reason with the term, its file:line and both sizes.
foreach(fault wrong_size_block wrong_size_bound)
  stride_scenario_test(NAME scenario_fault_plugin_${fault}_ideal SCENARIO stand.xml ENGINE ideal DURATION 2
    LOG_COMPLETE HIERARCHY ${fault_hierarchy}
    ARGS --set fault.fault=${fault} --set fault.from=100 --set fault.cycles=10
    CHECKS ${fault_safe} "cycles==400" "status.fallback==10" "status.solved==390" "fallbacks.0.index==100"
           "fallbacks.9.index==109" "fallbacks.0.reason~term 'fault' (" "fallbacks.0.reason~hrp2_stand_faults.xml:"
           "fallbacks.0.reason~the value written is 2 x")
endforeach()
stride_scenario_test(NAME scenario_fault_plugin_inf_bound_ideal SCENARIO stand.xml ENGINE ideal DURATION 2
  LOG_COMPLETE HIERARCHY ${fault_hierarchy}
  ARGS --set fault.fault=inf_bound --set fault.from=100 --set fault.cycles=10
  CHECKS ${fault_safe} "cycles==400" "status.solved==400")
# 6 ms asleep against a 4 ms budget: marked (>= 10: a loaded machine may push other cycles over too), the
# command kept (Solved).
stride_scenario_test(NAME scenario_fault_plugin_sleep_ideal SCENARIO stand.xml ENGINE ideal DURATION 2
  LOG_COMPLETE HIERARCHY ${fault_hierarchy}
  ARGS --set fault.fault=sleep --set fault.sleep=0.006 --set fault.from=100 --set fault.cycles=10
  CHECKS ${fault_safe} "cycles==400" "status.solved==400" "over_budget_cycles>=10")

# Safety limits (docs/reliability.md, "Safety limits"). Joint velocity limits: a fast turn of the right
# wrist (fixtures/hrp2_stand_fast_wrist.xml, 1 s, before the stand scenario's push at 2 s). Without the
# limits the wrist pitch reaches 3.4 × its URDF velocity (ideal; 3.2 × on ODE), so the "off" runs prove the
# scenario exceeds them (> 2 ×). With them no joint exceeds its limit by more than:
#  - ideal: 1e-6 relative. The engine applies the commanded q̈ exactly for the period (v += step q̈ on each
#    1 ms sub-step) and the bound with h = Δt makes v + Δt q̈ ≤ v_max; what is left is rounding and the
#    re-projection onto the stance contacts after each sub-step (measured ≤ 1e-6, the log's resolution);
#  - ode: 1 %. The torques realise the commanded q̈ up to the model's change within the held period; a 10 %
#    error on the largest commandable change of velocity per cycle, a_max Δt = 50 × 0.005 = 0.25 rad/s, is
#    1 % of the wrist pitch's 2.4 rad/s (measured 0.9995: below the limit).
set(fast_wrist ${CMAKE_CURRENT_SOURCE_DIR}/fixtures/hrp2_stand_fast_wrist.xml)
stride_scenario_test(NAME scenario_velocity_limits_ideal SCENARIO stand.xml ENGINE ideal DURATION 1 LOG_COMPLETE
  HIERARCHY ${fast_wrist}
  CHECKS ${fault_safe} "cycles==200" "status.solved==200" "joint_velocity.max_ratio<=1.000001")
stride_scenario_test(NAME scenario_velocity_limits_off_ideal SCENARIO stand.xml ENGINE ideal DURATION 1
  HIERARCHY ${fast_wrist} ARGS --set joint_limits.velocity_limits=false
  CHECKS "fell=false" "joint_velocity.max_ratio>2" "joint_velocity.joint=RARM_JOINT5")
stride_scenario_test(NAME scenario_velocity_limits_ode SCENARIO stand.xml ENGINE ode DURATION 1 LOG_COMPLETE
  HIERARCHY ${fast_wrist}
  CHECKS ${fault_safe} "cycles==200" "status.solved==200" "joint_velocity.max_ratio<=1.01")
stride_scenario_test(NAME scenario_velocity_limits_off_ode SCENARIO stand.xml ENGINE ode DURATION 1
  HIERARCHY ${fast_wrist} ARGS --set joint_limits.velocity_limits=false
  CHECKS "fell=false" "joint_velocity.max_ratio>2" "joint_velocity.joint=RARM_JOINT5")
# Output guard, rate limit: the stand scenario's push (2 s) makes the torques jump 2190 N m/s on ODE
# (2326 on the ideal engine); limited to 2000 N m/s by contacts.max_torque_rate, the largest change the host
# sees is exactly that, and the robot still stands. The effort clamp's fault (knees rated below what standing
# needs) is tested through the Controller (test_wholebody_plugin_safety).
stride_scenario_test(NAME scenario_torque_rate_limit_ode SCENARIO stand.xml ENGINE ode DURATION 3 LOG_COMPLETE
  ARGS --set contacts.max_torque_rate=2000
  CHECKS ${fault_safe} "cycles==600" "status.solved==600" "pushes.0.complete=true"
         "command.max_torque_rate_Nm_s<=2000.000001")
stride_scenario_test(NAME scenario_torque_rate_unlimited_ode SCENARIO stand.xml ENGINE ode DURATION 3
  CHECKS "fell=false" "command.max_torque_rate_Nm_s>2000" "contact_mismatch.cycles==0")

# Obstacles that start too close (docs/collision.md, "Starting too close" and "Which level"): poles through
# the right shoulder, the chest left of its middle and the left upper arm at the start (ideal engine; the ODE
# world would hold the pole inside the body), and a pole perceived through the shoulder mid-walk (controller
# only) on both engines. The robot keeps its feet; the `_unbounded` run gives the obstacle rows the unbounded
# separation demand of the plain damper and shows that it falls.
set(fixtures ${CMAKE_CURRENT_SOURCE_DIR}/fixtures)
set(unbounded "--set;obstacle_avoidance.inside_floor=margin;--set;obstacle_avoidance.recovery_speed=1000;--set;obstacle_avoidance.recovery_acceleration=1e9")
function(stride_obstacle_test name fixture engine duration checks extra)
  add_test(NAME ${name}
    COMMAND ${CMAKE_COMMAND}
      -DSTRIDE_SIM=$<TARGET_FILE:stride-sim> -DSCENARIO=${fixtures}/${fixture} -DENGINE=${engine}
      -DDURATION=${duration} -DOUT=${CMAKE_CURRENT_BINARY_DIR}/out/${name} "-DCHECKS=${checks}" "-DEXTRA=${extra}"
      -P ${CMAKE_CURRENT_SOURCE_DIR}/run_scenario.cmake)
  set_tests_properties(${name} PROPERTIES LABELS scenario TIMEOUT 300)
endfunction()
set(pole_checks "fell=false;command.non_finite_cycles==0;command.max_torque_ratio<=1")
stride_obstacle_test(scenario_pole_through_shoulder_ideal pole_through_shoulder.xml ideal 4
  "${pole_checks};start_obstacle_distance_m<-0.04;start_obstacle_distance_link~RARM" "")
stride_obstacle_test(scenario_pole_through_chest_left_ideal pole_through_chest_left.xml ideal 4
  "${pole_checks};start_obstacle_distance_m<-0.12;start_obstacle_distance_link~CHEST" "")
stride_obstacle_test(scenario_pole_through_left_arm_ideal pole_through_left_arm.xml ideal 4
  "${pole_checks};start_obstacle_distance_m<-0.04;start_obstacle_distance_link~LARM" "")
stride_obstacle_test(scenario_pole_through_left_arm_unbounded_ideal pole_through_left_arm.xml ideal 4
  "fell=true" "${unbounded}")
foreach(engine ideal ode)
  stride_obstacle_test(scenario_obstacle_appears_mid_walk_${engine} walk_obstacle_appears.xml ${engine} 5
    "fell=false;steps_taken>=4;command.non_finite_cycles==0;command.max_torque_ratio<=1" "")
endforeach()
