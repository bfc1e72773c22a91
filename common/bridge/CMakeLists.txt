# Conversions between the control/experiment structs and the generated IDL messages, and
# TraceSession: servo topics recorded to MCAP as their wire CDR.
add_library(servo_bridge STATIC
  component_conversions.cpp
  control_conversions.cpp
  experiment_trace.cpp
  git_revision.cpp
  release_clock.cpp
  trace_file.cpp
  trace_session.cpp
)
target_include_directories(servo_bridge PUBLIC ${SERVO_SOURCE_DIR}/common)
target_link_libraries(servo_bridge
  PUBLIC servo_idl servo_cdr servo_trace servo_experiment servo_control servo_components
  PRIVATE servo_warnings)
target_compile_definitions(servo_bridge PRIVATE SERVO_VERSION="${PROJECT_VERSION}")
