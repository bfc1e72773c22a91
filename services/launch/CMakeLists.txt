# servo-launch: the command line (launch_options), one run over the processes of a
# system file (orchestration, run_collector; each process a runtime::ChildProcess) and
# the files it writes (reporting). All but main.cpp is a library, tested in tests/launch.
add_library(servo_launch_core STATIC launch_options.cpp orchestration.cpp reporting.cpp
            run_collector.cpp)
target_include_directories(servo_launch_core PUBLIC ${SERVO_SOURCE_DIR}/services)
target_link_libraries(servo_launch_core
  PUBLIC servo_service servo_wire nlohmann_json::nlohmann_json
  PRIVATE CLI11::CLI11 servo_warnings)

add_executable(servo-launch main.cpp)
# --plots: servo-plot's library.
target_link_libraries(servo-launch PRIVATE servo_launch_core servo_plot servo_warnings)
