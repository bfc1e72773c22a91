# The wire side of the system: the IDL messages, their topic and enum names, their conversion
# to and from the control/experiment structs, and TraceSession: servo topics recorded to MCAP
# as their wire CDR. ("wire", not "bridge": the CAN bridge is services/can_bridge.)
add_library(servo_wire STATIC
  component_conversions.cpp
  control_conversions.cpp
  experiment_trace.cpp
  git_revision.cpp
  release_clock.cpp
  trace_file.cpp
  trace_session.cpp
)
target_include_directories(servo_wire PUBLIC ${SERVO_SOURCE_DIR}/common)
target_link_libraries(servo_wire
  PUBLIC servo_idl servo_cdr servo_trace servo_experiment servo_control servo_components
  PRIVATE servo_warnings)
target_compile_definitions(servo_wire PRIVATE SERVO_VERSION="${PROJECT_VERSION}")
