# The command-line tool, build/bin/smp.
# smp_run_dconnector_9pin: the main job (seed 1) must seat the DE-9 and say so.
find_package(CLI11 REQUIRED)
add_executable(smp_cli main.cc cli_support.cc describe.cc draw.cc graph.cc identify.cc plot.cc progress.cc render.cc replay.cc run.cc
                       sweep.cc sweep_compare.cc sweep_merge.cc sweep_rerun.cc tune.cc validate.cc)
find_package(Threads REQUIRED)
set_target_properties(smp_cli PROPERTIES OUTPUT_NAME smp)
target_link_libraries(smp_cli PRIVATE smp::smp smp::report smp::sim smp::montecarlo smp::identify smp::render CLI11::CLI11 fmt::fmt Threads::Threads)
target_compile_options(smp_cli PRIVATE -Wall -Wextra)
if(TARGET smp::ur AND TARGET smp::ursim)  # `smp run --robot` on a UR arm, `smp ursim`
  target_sources(smp_cli PRIVATE run_robot.cc ursim.cc)
  target_link_libraries(smp_cli PRIVATE smp::ur smp::ursim smp::ursweep)
  target_compile_definitions(smp_cli PRIVATE SMP_WITH_UR)
endif()
install(TARGETS smp_cli RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
if(SMP_BUILD_TESTS)
  set(DE9 ${PROJECT_SOURCE_DIR}/skills/dconnector_9pin.yaml)
  # smp_cli_check(NAME SCRIPT ARG...): `cmake -P SCRIPT` with the binary as SMP and ARGs as -D.
  function(smp_cli_check name script)
    list(TRANSFORM ARGN PREPEND "-D")
    add_test(NAME ${name}
             COMMAND ${CMAKE_COMMAND} -DSMP=$<TARGET_FILE:smp_cli> ${ARGN}
                     -P ${CMAKE_CURRENT_SOURCE_DIR}/${script})
  endfunction()
  # docs/primitives.md is what `smp describe --markdown` prints: the reference cannot go stale.
  smp_cli_check(primitives_reference_up_to_date check_reference.cmake
                REFERENCE=${PROJECT_SOURCE_DIR}/docs/primitives.md)
  # The field tables of docs/world-files.md and docs/sweeps.md are generated from the readers'.
  smp_cli_check(world_reference_up_to_date check_fields_reference.cmake
                FLAG=--world-markdown DOC=${PROJECT_SOURCE_DIR}/docs/world-files.md)
  smp_cli_check(sweep_reference_up_to_date check_fields_reference.cmake
                FLAG=--sweep-markdown DOC=${PROJECT_SOURCE_DIR}/docs/sweeps.md)
  smp_cli_check(tune_reference_up_to_date check_fields_reference.cmake
                FLAG=--tune-markdown DOC=${PROJECT_SOURCE_DIR}/docs/tuning.md)
  # Every skill, world, sweep and tune file the project ships validates, each by its own loader (no
  # warning either: a shipped file has none), the tutorial's steps (docs/tutorial.md) too.
  file(GLOB SMP_SHIPPED_FILES CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/skills/*.yaml
       ${PROJECT_SOURCE_DIR}/worlds/*.yaml ${PROJECT_SOURCE_DIR}/sweeps/*.yaml
       ${PROJECT_SOURCE_DIR}/tunes/*.yaml ${PROJECT_SOURCE_DIR}/docs/tutorial/*.yaml)
  add_test(NAME smp_validate_shipped_files COMMAND smp_cli validate ${SMP_SHIPPED_FILES})
  set_tests_properties(smp_validate_shipped_files PROPERTIES FAIL_REGULAR_EXPRESSION "warning|error")
  # A swept key the world lacks is refused by `smp validate` at its line, not only when the sweep
  # runs: one test checks the message, the other the exit code.
  set(SMP_BAD_SWEEP ${PROJECT_SOURCE_DIR}/tests/sweep_files/bad/unknown_swept_key.yaml)
  add_test(NAME smp_validate_refuses_an_unknown_swept_key COMMAND smp_cli validate ${SMP_BAD_SWEEP})
  set(bad_sweep_message "unknown_swept_key.yaml:11:3: error: trial 0 \\(seed 1\\): .*section 'mjcf' has no field")
  set_tests_properties(smp_validate_refuses_an_unknown_swept_key PROPERTIES
                       PASS_REGULAR_EXPRESSION "${bad_sweep_message}")
  add_test(NAME smp_validate_exits_nonzero_on_an_unknown_swept_key
           COMMAND smp_cli validate ${SMP_BAD_SWEEP})
  set_tests_properties(smp_validate_exits_nonzero_on_an_unknown_swept_key PROPERTIES WILL_FAIL ON)
  smp_cli_check(smp_draw_every_part_kind check_draw.cmake
                WORLD=${PROJECT_SOURCE_DIR}/worlds/dsub.yaml
                MJCF_WORLD=${PROJECT_SOURCE_DIR}/worlds/hex_peg.yaml
                OUT=${CMAKE_CURRENT_BINARY_DIR}/draw)
  smp_cli_check(smp_run_dconnector_9pin check_run.cmake
                SKILL=${DE9} OUT=${CMAKE_CURRENT_BINARY_DIR}/run_dconnector_9pin EXPECT_SEATED=ON)
  # The DE-9 skill unchanged on the PUMA 560 arm (issue 18): seats, and the trace has the arm's
  # joints, manipulability and damping.
  smp_cli_check(smp_run_dconnector_9pin_puma560 check_run.cmake
                SKILL=${DE9} WORLD=${PROJECT_SOURCE_DIR}/worlds/dconnector_9pin_puma560.yaml
                OUT=${CMAKE_CURRENT_BINARY_DIR}/run_dconnector_9pin_puma560 EXPECT_SEATED=ON
                "COLUMNS=arm.q1|arm.q6|arm.manipulability|arm.damping|truth.depth")
  # The fast skills unchanged on the UR5e arm with the e-Series' own force/torque sensor
  # (issue 33; worlds/dconnector_*pin_ur5e.yaml): each must seat, and the trace has the arm's
  # joints. (The DE-9's timed out on an arm until its edge search counted to where the tool comes
  # to rest, issue 35: its connector_width had counted on the ideal servo's overrun.)
  foreach(pins 9 25)
    smp_cli_check(smp_run_dconnector_${pins}pin_fast_ur5e check_run.cmake
                  SKILL=${PROJECT_SOURCE_DIR}/skills/dconnector_${pins}pin_fast.yaml
                  WORLD=${PROJECT_SOURCE_DIR}/worlds/dconnector_${pins}pin_ur5e.yaml
                  OUT=${CMAKE_CURRENT_BINARY_DIR}/run_dconnector_${pins}pin_fast_ur5e
                  EXPECT_SEATED=ON "COLUMNS=arm.q1|arm.q6|arm.manipulability|truth.depth")
  endforeach()
  # The round peg (issue 14): from on the hole's axis, and 2 mm off it and 1 deg tilted, where
  # the spiral search must find the hole.
  set(PEG ${PROJECT_SOURCE_DIR}/skills/peg_in_hole.yaml)
  smp_cli_check(smp_run_peg_in_hole check_run.cmake
                SKILL=${PEG} OUT=${CMAKE_CURRENT_BINARY_DIR}/run_peg_in_hole EXPECT_SEATED=ON)
  smp_cli_check(smp_run_peg_in_hole_off_axis check_run.cmake
                SKILL=${PEG} OUT=${CMAKE_CURRENT_BINARY_DIR}/run_peg_in_hole_off_axis
                EXPECT_SEATED=ON
                "SETS=start.position_error=[0.0014,-0.0014,0]|start.rotation_error=[0.0123,0.0123,0]")
  # The fast pegs' goal counts from the landing (issue 35): a slow servo (16 ms) lets the tool sag
  # 0.45 mm before the skill starts, so the tip on the floor with a stiff grasp left the tool
  # short of the old goal's 12 mm from the start (timed out, seated); now it stands on the floor
  # floor_depth below the landing. From on the axis the tip goes in untouched (straight_in). A
  # square peg jammed 6 mm down behind a soft grasp and an 18.5 ms servo (the real-arm sweep's
  # seed 175102) is not called seated.
  set(PEG_FAST ${PROJECT_SOURCE_DIR}/skills/peg_in_hole_fast.yaml)
  set(RECT_FAST ${PROJECT_SOURCE_DIR}/skills/rect_peg_fast.yaml)
  set(sagged --world ${PROJECT_SOURCE_DIR}/worlds/peg_in_hole.yaml --seed 152008
      --set start.position_error.x=-0.42mm --set start.position_error.y=-0.43mm
      --set servo.weld_timeconst=16ms --set grasp.linear_stiffness=28N/mm)
  list(JOIN sagged "|" sagged)
  smp_cli_check(smp_run_peg_in_hole_fast_sagged_start_seats check_transition.cmake
                SKILL=${PEG_FAST} OUT=${CMAKE_CURRENT_BINARY_DIR}/run_peg_fast_sagged
                EXPECT=seated FROM_STATE=deep TO_STATE=seated EVENT=floor.contact
                "ARGS=${sagged}")
  smp_cli_check(smp_run_peg_in_hole_fast_on_the_axis_goes_straight_in check_transition.cmake
                SKILL=${PEG_FAST} OUT=${CMAKE_CURRENT_BINARY_DIR}/run_peg_fast_straight_in
                EXPECT=seated FROM_STATE=approach TO_STATE=straight_in
                EVENT=approach/distance.limit
                "ARGS=--world|${PROJECT_SOURCE_DIR}/worlds/peg_in_hole.yaml|--seed|1")
  set(rect_jam --world ${PROJECT_SOURCE_DIR}/worlds/rect_peg.yaml --seed 175102
      --set start.position_error.x=-0.62mm --set start.position_error.y=-1.956mm
      --set start.rotation_error.x=-0.48deg --set start.rotation_error.y=-0.313deg
      --set part.friction=0.282 --set rect_peg.clearance=0.04mm --set grasp.linear_stiffness=10.5N/mm
      --set part.mass=49g --set servo.weld_timeconst=18.5ms --set servo.dead_time=3.8ms
      --set receptacle.yaw=0.51deg --set receptacle.tilt_x=0.259deg --set receptacle.tilt_y=0.099deg
      --set grasp.linear_damping=11.36 --set grasp.angular_damping=0.0577 --set grasp.slip_force=31N
      --set grasp.slip_torque=0.833)
  list(JOIN rect_jam "|" rect_jam)
  smp_cli_check(smp_run_rect_peg_fast_jammed_is_not_seated check_transition.cmake
                SKILL=${RECT_FAST} OUT=${CMAKE_CURRENT_BINARY_DIR}/run_rect_fast_jammed
                EXPECT=timed_out FROM_STATE=enter TO_STATE=timed_out "ARGS=${rect_jam}")
  # The fast skills (issue 15) in the corner of their physics range that stalled the first fast
  # DE-9 short of the floor: the pins at the datasheet's mating force (3.3 N a contact), the grasp
  # at half its stiffness and the walls at the highest friction. Each must seat and say so.
  foreach(pins 9 25)
    smp_cli_check(smp_run_dconnector_${pins}pin_fast_at_the_datasheet_force check_run.cmake
                  SKILL=${PROJECT_SOURCE_DIR}/skills/dconnector_${pins}pin_fast.yaml
                  OUT=${CMAKE_CURRENT_BINARY_DIR}/run_dconnector_${pins}pin_fast EXPECT_SEATED=ON
                  "SETS=dsub.pin_force_per_contact=3.3N|grasp.linear_stiffness=10000|part.friction=0.5")
  endforeach()
  # A DE-9 plug started 3 deg tilted about x jams (docs/results.md, section 6.1): the skill must
  # say so, not declare the goal.
  smp_cli_check(smp_run_jammed_is_a_failure check_transition.cmake
                SKILL=${DE9} OUT=${CMAKE_CURRENT_BINARY_DIR}/run_jammed EXPECT=jammed
                "ARGS=--seed|30110|--set|start.rotation_error.x=3deg|--set|start.rotation_error.y=0deg")
  # A plug caught by one end of the mouth, which the tool's turn (jam_tilt) tells: started 2.2 mm
  # off in x and pitched 1.2 deg about y, it dips its end 1.477 mm into the mouth, which the entry
  # test then took for "in" (entry_depth until issue 34's sweeps over the protocols; floor_travel
  # with it), and is caught 2.5 mm deep (with jam_tilt=30deg and jam_torque=5Nm: a FALSE GOAL
  # 3.0 mm deep). With the skill's own entry_depth, 2 mm, the same start seats. The held-out
  # trials' jams that this test held before (sweeps/dconnector_25pin_fast.yaml's trial 470, issue
  # 15's trial 616) seat since issue 35's changes to the skill.
  set(caught_by_one_end --world ${PROJECT_SOURCE_DIR}/worlds/dconnector_25pin_fast.yaml --seed 81470
      --set dsub.clearance=0.2mm --set start.position_error.x=2.2mm
      --set start.position_error.y=0.33mm --set start.position_error.z=0.43mm
      --set start.rotation_error.x=0.5deg --set start.rotation_error.y=-1.2deg
      --set start.rotation_error.z=0.2deg)
  list(JOIN caught_by_one_end "|" caught_by_one_end_args)
  smp_cli_check(smp_run_dconnector_25pin_fast_caught_by_one_end_is_jammed check_transition.cmake
                SKILL=${PROJECT_SOURCE_DIR}/skills/dconnector_25pin_fast.yaml
                OUT=${CMAKE_CURRENT_BINARY_DIR}/run_jammed_25pin_fast EXPECT=jammed
                TO_STATE=jammed EVENT=tilted.limit
                "ARGS=${caught_by_one_end_args}|--set|entry_depth=1.477mm|--set|floor_travel=6.5mm")
  smp_cli_check(smp_run_dconnector_25pin_fast_caught_by_one_end_start_seats check_transition.cmake
                SKILL=${PROJECT_SOURCE_DIR}/skills/dconnector_25pin_fast.yaml
                OUT=${CMAKE_CURRENT_BINARY_DIR}/run_caught_start_25pin_fast EXPECT=seated
                FROM_STATE=seating TO_STATE=mated EVENT=mated.goal
                "ARGS=${caught_by_one_end_args}")
  # The fast DE-9 on the UR5e whose push lands on the shell's face and, with entry_depth set too
  # short (0.2 mm), reads the grasp's give as entering (the start of
  # sweeps/dconnector_9pin_fast_ur5e.yaml's first run, seed 130012, whose push read it so with
  # the landing force then 1 N; since issue 35 that run seats): the seat push passes floor_force
  # short of floor_travel, and the skill says blocked (with --set floor_travel=1mm the jam tests
  # catch it, the plug 0.4 mm deep).
  set(on_the_face --world ${PROJECT_SOURCE_DIR}/worlds/dconnector_9pin_ur5e.yaml --seed 130012
      --set entry_depth=0.2mm --set dsub.clearance=0.2mm
      --set start.position_error.x=0.00051690251487150206
      --set start.position_error.y=0.0017284817330328443
      --set start.position_error.z=0.00055354247593048314
      --set start.rotation_error.x=0.00059563266744777372
      --set start.rotation_error.y=-0.0090813223158424383
      --set start.rotation_error.z=0.01416907986837769)
  list(JOIN on_the_face "|" on_the_face)
  smp_cli_check(smp_run_dconnector_9pin_fast_on_the_face_is_blocked check_transition.cmake
                SKILL=${PROJECT_SOURCE_DIR}/skills/dconnector_9pin_fast.yaml
                OUT=${CMAKE_CURRENT_BINARY_DIR}/run_on_the_face EXPECT=blocked
                FROM_STATE=enter TO_STATE=blocked EVENT=floor.limit "ARGS=${on_the_face}")
  # The fast D-sub skill (skills/dsub_fast.yaml) with sweeps/dsub_C_fast.yaml's DC-37 numbers,
  # started 2.2 mm off in x and pitched 1.75 deg about y: an end dips into the mouth, the seat push
  # turns the tool 2 deg, the plug is backed out and searched for again, jams again the same way,
  # and the skill says so. (With sweeps/dsub_D_fast.yaml's entry_depth, 2.5 mm, it seats.)
  set(DSUB_FAST ${PROJECT_SOURCE_DIR}/skills/dsub_fast.yaml)
  set(dc37 --world ${PROJECT_SOURCE_DIR}/worlds/dconnector_25pin_fast.yaml --max-time 30
      --set dsub.shell=C --set edge_arm=27mm --set dsub.clearance=0.2mm --set jam_tilt=2deg
      --set tilt_y_admittance=0rad/s/Nm --set search_yaw=1rad/s/Nm --set upright_slack=0.5deg
      --set floor_force=150N --set seat_admittance=0.0876mm/s/N --set seat_max_force=240N
      --set grasp.slip_force=300N --set supervisor.max_force=350N --seed 1
      --set start.position_error.x=2.2mm --set start.rotation_error.y=-1.75deg)
  list(JOIN dc37 "|" dc37)
  smp_cli_check(smp_run_dsub_fast_backs_out_then_says_jammed check_transition.cmake
                SKILL=${DSUB_FAST} OUT=${CMAKE_CURRENT_BINARY_DIR}/run_dsub_fast_jammed_twice
                EXPECT=jammed FROM_STATE=enter TO_STATE=back_out EVENT=tilted.limit
                "ARGS=${dc37}")
  smp_cli_check(smp_run_dsub_fast_deeper_entry_seats check_transition.cmake
                SKILL=${DSUB_FAST} OUT=${CMAKE_CURRENT_BINARY_DIR}/run_dsub_fast_deeper_entry
                EXPECT=seated FROM_STATE=enter TO_STATE=seating EVENT=floor.limit
                "ARGS=${dc37}|--set|entry_depth=2.5mm")
  smp_cli_check(smp_graph_draws_the_states check_graph.cmake
                SKILL=${PROJECT_SOURCE_DIR}/skills/dsub.yaml OUT=${CMAKE_CURRENT_BINARY_DIR}/graph)
  smp_cli_check(smp_run_video check_video.cmake SKILL=${DE9} OUT=${CMAKE_CURRENT_BINARY_DIR}/video)
  smp_cli_check(smp_run_false_goal_says_so check_false_goal.cmake
                SKILL=${DE9} OUT=${CMAKE_CURRENT_BINARY_DIR}/run_false_goal)
  # `smp run --realtime` for 3 s of wall-clock time: the runner's counts on screen and in
  # summary.json, its warnings when SCHED_FIFO or locked memory are refused.
  smp_cli_check(smp_run_realtime check_realtime.cmake
                SKILL=${DE9} OUT=${CMAKE_CURRENT_BINARY_DIR}/run_realtime)
  smp_cli_check(smp_sweep_same_results_for_any_jobs check_sweep.cmake
                SWEEP=${PROJECT_SOURCE_DIR}/tests/sweep_files/smoke.yaml
                OUT=${CMAKE_CURRENT_BINARY_DIR}/sweep_smoke)
  # `smp sweep rerun`: trial 2 of a 3-trial sweep run again from results.csv's rerun column ends
  # as the sweep's row says.
  smp_cli_check(smp_sweep_rerun_reproduces_a_trial check_sweep_rerun.cmake
                SWEEP=${PROJECT_SOURCE_DIR}/tests/sweep_files/rerun.yaml
                OUT=${CMAKE_CURRENT_BINARY_DIR}/sweep_rerun)
  # `smp sweep compare`: a run is no different from itself; runs of other trials are refused.
  smp_cli_check(smp_sweep_compare check_sweep_compare.cmake
                SWEEP=${PROJECT_SOURCE_DIR}/tests/sweep_files/compare.yaml
                OTHER=${PROJECT_SOURCE_DIR}/tests/sweep_files/rerun.yaml
                OUT=${CMAKE_CURRENT_BINARY_DIR}/sweep_compare)
  # `smp tune` (docs/tuning.md): a tiny tune run whole, stopped by SIGINT and resumed to the same
  # result, an infeasible one (exit 1) and a bad tune file (exit 2).
  add_test(NAME smp_tune_cli
           COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/check_tune.sh $<TARGET_FILE:smp_cli>
                   ${PROJECT_SOURCE_DIR}/tests/tune_files/fast_peg_tune.yaml
                   ${CMAKE_CURRENT_BINARY_DIR}/tune_cli)
  smp_cli_check(smp_replay_matches_its_run check_replay.cmake
                SKILL=${DE9} OUT=${CMAKE_CURRENT_BINARY_DIR}/replay_dconnector_9pin)
  # Bad options and inputs refused with exit 2 and their message (docs/cli.md).
  smp_cli_check(smp_refuses_bad_input check_refusals.cmake SKILL=${DE9}
                SWEEP=${PROJECT_SOURCE_DIR}/tests/sweep_files/smoke.yaml
                OUT=${CMAKE_CURRENT_BINARY_DIR}/refusals)
  # A full disk (a 1 MB tmpfs): exit 3, the file and the reason named, the trace in whole rows.
  add_test(NAME smp_run_full_disk
           COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/check_full_disk.sh $<TARGET_FILE:smp_cli>
                   ${DE9} ${CMAKE_CURRENT_BINARY_DIR}/run_full_disk)
  set_tests_properties(smp_run_full_disk PROPERTIES SKIP_RETURN_CODE 77)
  # SIGTERM, SIGINT and SIGKILL during a run: the trace reads back whole, seq without a gap.
  # `smp render`: an --out like an ffmpeg option or URL is a file; SIGTERM/SIGINT leave nothing.
  add_test(NAME smp_render_interrupted
           COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/check_render_interrupt.sh $<TARGET_FILE:smp_cli>
                   ${DE9} ${CMAKE_CURRENT_BINARY_DIR}/render_interrupted)
  add_test(NAME smp_run_interrupted
           COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/check_interrupt.sh $<TARGET_FILE:smp_cli>
                   ${DE9} ${CMAKE_CURRENT_BINARY_DIR}/run_interrupted ${CMAKE_COMMAND})
endif()

# smp identify fits the cell to a robot's identification run (docs/identify.md): here a cell
# whose servo is known stands for the robot.
if(SMP_BUILD_TESTS)
  add_test(NAME smp_identify_cell
           COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/check_identify.sh $<TARGET_FILE:smp_cli>
                   ${CMAKE_COMMAND} ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/identify_cell cell)
  set_tests_properties(smp_identify_cell PROPERTIES TIMEOUT 120)
endif()

# Skills on the emulated UR5e over UR's protocols (docs/hardware-ur.md): `smp ursim` on a
# loopback address of its own, `smp run --robot` against it. The driver's own ports (50001-50004)
# are the same for every run: they hold the emulator tests' lock.
if(SMP_BUILD_TESTS AND TARGET smp::ursim)
  set(UR5E_ROBOT ${PROJECT_SOURCE_DIR}/robots/ur5e_ursim.yaml)
  # ursim_check(NAME WORLD SKILL HOST EXPECT [ARGS...]): check_ursim_run.sh.
  function(ursim_check name world skill host expect)
    add_test(NAME ${name}
             COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/check_ursim_run.sh $<TARGET_FILE:smp_cli>
                     ${CMAKE_COMMAND} ${PROJECT_SOURCE_DIR}/worlds/${world}
                     ${PROJECT_SOURCE_DIR}/skills/${skill} ${UR5E_ROBOT} ${host}
                     ${CMAKE_CURRENT_BINARY_DIR}/${name} ${expect} ${ARGN})
    # Alone: the emulator's 500 Hz cell and the driver's cycle need the machine's two cores (under
    # a parallel test's load the emulator misses cycles and the driver rightly says stale_state).
    set_tests_properties(${name} PROPERTIES TIMEOUT 120 RESOURCE_LOCK ur_controller_ports
                                            RUN_SERIAL TRUE)
  endfunction()
  # The fast DE-9 and DB-25 seat on the emulated arm as in the lockstep UR5e worlds, unchanged.
  ursim_check(smp_ursim_dconnector_9pin_fast dconnector_9pin_ur5e.yaml dconnector_9pin_fast.yaml
              127.0.0.21 seated)
  ursim_check(smp_ursim_dconnector_25pin_fast dconnector_25pin_ur5e.yaml
              dconnector_25pin_fast.yaml 127.0.0.22 seated)
  # A controller whose force limit is 20 N stops the arm in a protective stop at the first
  # firm contact: the run ends with the fault protective_stop, the part not seated.
  ursim_check(smp_ursim_protective_stop dconnector_9pin_ur5e.yaml dconnector_9pin_fast.yaml
              127.0.0.23 protective_stop --protective-stop-force 20)
  # The identification run over the protocols, the cell fitted to it (docs/identify.md).
  add_test(NAME smp_identify_ursim
           COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/check_identify.sh $<TARGET_FILE:smp_cli>
                   ${CMAKE_COMMAND} ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/identify_ursim
                   ursim 127.0.0.41)
  set_tests_properties(smp_identify_ursim PROPERTIES TIMEOUT 120 RESOURCE_LOCK ur_controller_ports
                                                     RUN_SERIAL TRUE)
  # The cell's own F/T sensor instead of the controller's: an ATI Net F/T over RDT (UDP).
  set(UR5E_ROBOT ${PROJECT_SOURCE_DIR}/robots/ur5e_ursim_netft.yaml)
  ursim_check(smp_ursim_netft_dconnector_9pin_fast dconnector_9pin_ur5e.yaml
              dconnector_9pin_fast.yaml 127.0.0.34 seated --netft)
  set(UR5E_ROBOT ${PROJECT_SOURCE_DIR}/robots/ur5e_ursim.yaml)
  # Faults injected 1 s after the driver's program connects back, the arm then moving down to
  # the connector: each ends the run with its fault named, the arm halted, every row kept.
  # A controller that goes silent (its socket open, as a pulled cable looks) is stale_state; a
  # closed RTDE socket connection_lost; the program's reverse socket closed command_link_lost.
  # Packages dropped, repeated or late for longer than link.stale_cycles (20 ms) are stale_state;
  # a 10 ms gap is ridden through and the part seats. A frozen F/T reading is the supervisor's
  # frozen_sensor; a joint that reaches its position limit the controller's protective stop.
  foreach(fault emergency_stop/emergency_stop/24 rtde_stop/stale_state/26
                rtde_close/connection_lost/27 reverse_close/command_link_lost/28
                rtde_drop:0.01/seated/29 rtde_drop:0.05/stale_state/30
                rtde_repeat:0.05/stale_state/31 ft_freeze/frozen_sensor/32
                joint_limit/protective_stop/33)
    string(REPLACE "/" ";" parts ${fault})
    list(GET parts 0 injected)
    list(GET parts 1 named)
    list(GET parts 2 address)
    string(REPLACE ":" "@1.0:" at ${injected})
    if(at STREQUAL injected)
      set(at ${injected}@1.0)
    endif()
    string(REGEX REPLACE "[:.]" "_" name ${injected})
    ursim_check(smp_ursim_fault_${name} dconnector_9pin_ur5e.yaml dconnector_9pin_fast.yaml
                127.0.0.${address} ${named} --fault ${at})
  endforeach()
  # A program that stops reading its reverse socket goes on with its last command, which is
  # harmless and invisible until the skill changes its command: then the controller's target
  # speed no longer follows (20 ms), the run ends in command_link_lost and the driver replaces
  # the program by one that stops the arm. The bounds start from the injection, so they hold the
  # skill's next change of command too (lift_clear's constant move: about 80 ms).
  ursim_check(smp_ursim_fault_reverse_unread dconnector_9pin_ur5e.yaml dconnector_9pin_fast.yaml
              127.0.0.35 command_link_lost --fault reverse_unread@1.0)
  set_tests_properties(smp_ursim_fault_reverse_unread PROPERTIES ENVIRONMENT "HALT_BOUNDS=0.2 0.3")
  # `smp sweep --ursim`: 4 trials over the protocols, two emulated controllers at once
  # (127.0.0.60-61), against the same 4 in the cell (check_sweep_ursim.sh).
  add_test(NAME smp_sweep_ursim
           COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/check_sweep_ursim.sh $<TARGET_FILE:smp_cli>
                   ${CMAKE_COMMAND} ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/sweep_ursim)
  set_tests_properties(smp_sweep_ursim PROPERTIES TIMEOUT 180 RESOURCE_LOCK ur_controller_ports
                                                  RUN_SERIAL TRUE)
endif()

# Sharded sweeps (issue 17's scale-out, docs/scale-out.md): `smp sweep --shard K/N|slurm|k8s`
# and `smp sweep merge`; the shards, their manifests and digests and the merge are
# smp::montecarlo's (shard_manifest.h, sweep_merge.h, file_digest.h).
if(SMP_BUILD_TESTS)
  # A sweep run whole and as three shards (K/N, a Slurm array task's and a Kubernetes pod's
  # environment), merged: the same results.csv, states.dot and summary.json; then what the merge
  # refuses.
  smp_cli_check(smp_sweep_shards_merge_to_the_whole check_sweep_shards.cmake
                SWEEP=${PROJECT_SOURCE_DIR}/tests/sweep_files/smoke.yaml
                OUT=${CMAKE_CURRENT_BINARY_DIR}/sweep_shards)
  # The same on a real one-node Slurm cluster (a 4-task array and its merge): skipped (77) where
  # the daemons cannot start; not under the sanitizers (nothing of smp's own runs there that the
  # test above does not run).
  if(NOT SMP_SANITIZE)
    add_test(NAME smp_sweep_on_slurm
             COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/check_slurm_sweep.sh $<TARGET_FILE:smp_cli>
                     ${PROJECT_SOURCE_DIR}/tests/sweep_files/smoke.yaml
                     ${CMAKE_CURRENT_BINARY_DIR}/sweep_slurm ${CMAKE_COMMAND})
    set_tests_properties(smp_sweep_on_slurm PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 300
                         RESOURCE_LOCK slurm_ports)
  endif()
endif()
