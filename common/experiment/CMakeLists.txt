# Experiment files, the in-process composition of the control core, and
# the result files (metrics.json, per-controller CSV).
file(GLOB servo_experiment_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(servo_experiment STATIC ${servo_experiment_sources})
target_include_directories(servo_experiment PUBLIC ${SERVO_SOURCE_DIR}/common)
target_link_libraries(servo_experiment
  PUBLIC servo_control servo_components servo_config nlohmann_json::nlohmann_json
  PRIVATE servo_warnings)
