# Multi-process tests over DDS on loopback. Each runs in its own DDS domain,
# bounds its loops in count and time, and ends only the processes it started.
set(service_test_env
  "SERVO_BIN=${CMAKE_RUNTIME_OUTPUT_DIRECTORY}"
  "SERVO_SOURCE=${SERVO_SOURCE_DIR}")
set(service_programs servo-experiment servo-launch servo-rig-sim servo-observer servo-controller
    servo-supervisor servo-node)

function(add_service_test name script domain timeout)
  add_test(NAME services.${name}
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/${script} ${ARGN}
           WORKING_DIRECTORY ${SERVO_SOURCE_DIR})
  set_tests_properties(services.${name} PROPERTIES
    ENVIRONMENT "${service_test_env};SERVO_DDS_DOMAIN=${domain}"
    TIMEOUT ${timeout} LABELS "services;process")
endfunction()

add_service_test(lockstep_reproduces_in_process lockstep_equivalence.sh 150 600)
add_service_test(node_lockstep_reproduces_in_process lockstep_equivalence.sh 157 300
                 config/system/sim_node_lockstep.yaml)
add_service_test(node_runs_a_registered_law_as_in_process new_law_equivalence.sh 158 300
                 config/system/sim_node_lockstep.yaml)
add_service_test(processes_run_a_registered_law_as_in_process new_law_equivalence.sh 159 400
                 config/system/sim_lockstep.yaml)
add_service_test(scripted_switch_is_bumpless scripted_switch.sh 151 300)
add_service_test(bad_controller_is_clamped_then_trips bad_controller.sh 152 300)
add_service_test(killed_controller_falls_back killed_controller.sh 153 300)
add_service_test(nan_output_is_rejected nan_output.sh 154 300)
add_service_test(bad_config_stops_before_dds bad_config.sh 155 120)
add_service_test(realtime_run_tracks realtime_run.sh 156 200)
# Alone on the machine: its processes run SCHED_FIFO at 1 kHz.
set_tests_properties(services.realtime_run_tracks PROPERTIES RUN_SERIAL TRUE)
# Disabled once (per-process real time lost tracking in 2 of 7 runs at
# start-up); with 20 handshake cycles, paced, 5 of 5 tracked without a switch
# (RMSE 0.00885-0.00892 deg against 0.00892 in process).
