include(GoogleTest)
# Every operator new of a test binary counted (tests/support/allocation_counter.h),
# for the no-allocation tests of the control step, the supervisor, a node cycle and
# the recording path. An object library, so its replacement operator new is always linked.
add_library(servo_allocation_counter OBJECT support/allocation_counter.cpp)
target_include_directories(servo_allocation_counter PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/support)
target_link_libraries(servo_allocation_counter PRIVATE servo_warnings)
# One folder of tests an area; each folder owns its CMakeLists.txt.
foreach(area control config experiment trace dds runtime supervision components services mcap_node
        bridge plot recorder servoctl launch security style can systemd faults node shm live)
  add_subdirectory(${area})
endforeach()
