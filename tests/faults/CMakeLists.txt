# The fault matrix (issue 13): each victim, SIGKILLed or frozen 2 s (and
# "readers": 10 servoctl readers joining, nothing killed), in real
# time and in lockstep; the declared outcome, the periods to it, the current,
# the speed, and every survivor exiting 0 on SIGTERM. Domains 220-229 (one a
# mode); the cases of a mode run one after another (RUN_SERIAL): they share
# the domain, and real time needs the machine.
add_executable(fault_probe fault_probe.cpp)
target_link_libraries(fault_probe PRIVATE servo_service servo_warnings)

set(fault_victims observer supervisor rig active restart_active fallback recorder stop_supervisor
    stop_rig readers)
foreach(mode realtime lockstep)
  if(mode STREQUAL realtime)
    set(domain 220)
  else()
    set(domain 221)
  endif()
  foreach(victim ${fault_victims})
    add_test(NAME faults.${victim}.${mode}
             COMMAND python3 ${CMAKE_CURRENT_SOURCE_DIR}/fault_case.py ${victim} ${mode}
             WORKING_DIRECTORY ${SERVO_SOURCE_DIR})
    set_tests_properties(faults.${victim}.${mode} PROPERTIES
      ENVIRONMENT "SERVO_BIN=${CMAKE_RUNTIME_OUTPUT_DIRECTORY};SERVO_SOURCE=${SERVO_SOURCE_DIR};FAULT_PROBE=$<TARGET_FILE:fault_probe>;SERVO_DDS_DOMAIN=${domain}"
      TIMEOUT 240 LABELS "faults;process" RUN_SERIAL TRUE)
    # Real time was DISABLED until the start-up fix (the rig's 20 handshake
    # cycles): a start now and then ended in the hard overspeed before any
    # injection. After it, 45 of 45 real-time cases passed by hand (five
    # rounds, one beside two busy loops; 2026-12-22) and 9 of 9 in a
    # clean-clone CI run.
  endforeach()
endforeach()
