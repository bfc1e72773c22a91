# servo-plot: trace decoding, the PNGs gnuplot draws, and the command line.
add_executable(servo_plot_tests plot_test.cpp)
target_include_directories(servo_plot_tests PRIVATE ${SERVO_SOURCE_DIR}/tests/wire)
target_link_libraries(servo_plot_tests PRIVATE servo_plot GTest::gtest_main servo_warnings)
target_compile_definitions(servo_plot_tests PRIVATE
  SERVO_CONFIG_DIR="${SERVO_CONFIG_DIR}" SERVO_PLOT_EXE="$<TARGET_FILE:servo-plot>")
add_dependencies(servo_plot_tests servo-plot)
gtest_discover_tests(servo_plot_tests DISCOVERY_TIMEOUT 30 PROPERTIES TIMEOUT 120)
# Drawing runs gnuplot, and the command line test servo-plot.
servo_gtest_labels(servo_plot_tests unit PROCESS "^(WritePlots|ServoPlot)\\.")
