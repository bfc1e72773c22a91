# The CAN layer, CANopen and CiA 402, the simulated drive and the CAN drive rig.
file(GLOB can_tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
add_executable(can_tests ${can_tests})
target_link_libraries(can_tests PRIVATE servo_can_drive_rig servo_can_drive_sim_loop servo_experiment
                      GTest::gtest_main servo_warnings)
target_compile_definitions(can_tests PRIVATE SERVO_CONFIG_DIR="${SERVO_CONFIG_DIR}"
                           SERVO_CAN_DRIVE_SIM="$<TARGET_FILE:servo-can-drive-sim>")
add_dependencies(can_tests servo-can-drive-sim)
# servo-can's commands (can_tool_test.cpp).
target_link_libraries(can_tests PRIVATE servo_can_tool_core)
gtest_discover_tests(can_tests DISCOVERY_TIMEOUT 30)
# The simulated drive runs in a thread of the test, except where a test starts it as a process
# (DriveProcess) or forks a bus peer.
servo_gtest_labels(can_tests unit can PROCESS "^(DriveProcess\\..*|VirtualBus\\.WorksBetweenProcesses)$")

# Multi-process: servo-can-bridge, servo-can-drive-sim and the services over
# DDS on loopback and a virtual bus in /dev/shm; bounded in time.
set(can_test_env "SERVO_BIN=${CMAKE_RUNTIME_OUTPUT_DIRECTORY}" "SERVO_SOURCE=${SERVO_SOURCE_DIR}")
function(add_can_process_test name script domain timeout)
  add_test(NAME can.${name} COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/${script} ${ARGN}
           WORKING_DIRECTORY ${SERVO_SOURCE_DIR})
  set_tests_properties(can.${name} PROPERTIES
    ENVIRONMENT "${can_test_env};SERVO_DDS_DOMAIN=${domain}" TIMEOUT ${timeout} LABELS "can;services;process")
endfunction()
if(TARGET servo-can-bridge)
  add_can_process_test(socketcan_unavailable_says_so socketcan_unavailable.sh 210 120)
  add_can_process_test(sdo_abort_stops_startup sdo_abort_at_startup.sh 211 120)
  add_can_process_test(lockstep_sine_matches_sim_and_log_reads_back lockstep_sine.sh 212 1500)
  add_can_process_test(node_lockstep_equals_processes node_lockstep.sh 213 900)
  add_can_process_test(node_lost_is_the_drives_safe_stop node_master_lost.sh 214 300)
  add_can_process_test(drive_fault_reaches_the_supervisor node_drive_fault.sh 215 600)
  add_can_process_test(sigterm_stops_the_motor_then_releases bridge_sigterm_stop.sh 216 300)
  add_can_process_test(eds_identity_checked_at_startup eds_identity_at_startup.sh 217 120)
  # Real time: alone on the machine.
  set_tests_properties(can.node_lost_is_the_drives_safe_stop PROPERTIES RUN_SERIAL TRUE)
endif()
# servo-can and the simulated drive only: no bridge, no DDS.
if(TARGET servo-can)
  add_can_process_test(servo_can_commissions_the_sim_drive can_tool_test.sh 229 120)
endif()
