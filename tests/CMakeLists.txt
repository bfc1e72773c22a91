include(GoogleTest)
# Every operator new of a test binary counted (tests/support/allocation_counter.h),
# for the no-allocation tests of the control step, the supervisor, a node cycle and
# the recording path. An object library, so its replacement operator new is always linked.
add_library(servo_allocation_counter OBJECT support/allocation_counter.cpp)
target_include_directories(servo_allocation_counter PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/support)
target_link_libraries(servo_allocation_counter PRIVATE servo_warnings)
# Every test carries exactly one tier label beside its area labels (the README's table of them):
#   unit     a gtest of pure code in one process: no DDS participant, no child process;
#   process  starts DDS participants or child processes on this machine;
#   system   boots systemd (the sandbox tests) or builds a fresh Debian root.
# A test of add_test takes its tier in LABELS; a gtest binary's in servo_gtest_labels.
# tests.every_test_has_one_tier fails naming each test without one.

# servo_gtest_labels(TARGET TIER [AREA...] [PROCESS REGEX]): labels TARGET's discovered tests
# TIER and the AREAs; those whose names match REGEX get `process` instead of TIER. Call it after
# gtest_discover_tests(TARGET): the discovered tests exist only when ctest runs, and
# gtest_discover_tests passes one label only, so a file that ctest includes after the
# discovery adds them (in ctest, set_tests_properties adds LABELS to those a test has).
function(servo_gtest_labels target tier)
  cmake_parse_arguments(PARSE_ARGV 2 arg "" "PROCESS" "")
  set(labels ${tier} ${arg_UNPARSED_ARGUMENTS})
  set(process_labels process ${arg_UNPARSED_ARGUMENTS})
  set(regex "${arg_PROCESS}")
  if(NOT regex)
    set(regex "^$")  # no test has an empty name
  endif()
  file(WRITE "${CMAKE_CURRENT_BINARY_DIR}/${target}_labels.cmake"
       "foreach(test IN LISTS ${target}_TESTS)\n"
       "  if(test MATCHES [==[${regex}]==])\n"
       "    set_tests_properties(\"\${test}\" PROPERTIES LABELS \"${process_labels}\")\n"
       "  else()\n"
       "    set_tests_properties(\"\${test}\" PROPERTIES LABELS \"${labels}\")\n"
       "  endif()\n"
       "endforeach()\n")
  set_property(DIRECTORY APPEND PROPERTY TEST_INCLUDE_FILES
               "${CMAKE_CURRENT_BINARY_DIR}/${target}_labels.cmake")
endfunction()

# One folder of tests an area; each folder owns its CMakeLists.txt.
foreach(area control config experiment trace dds runtime supervision components services mcap_node
        wire plot recorder servoctl launch security style can systemd faults node shm live)
  add_subdirectory(${area})
endforeach()

add_test(NAME tests.every_test_has_one_tier
         COMMAND python3 ${CMAKE_CURRENT_SOURCE_DIR}/support/check_tier_labels.py
                 ${CMAKE_CTEST_COMMAND} ${CMAKE_BINARY_DIR})
set_tests_properties(tests.every_test_has_one_tier PROPERTIES LABELS "process;style" TIMEOUT 120)
