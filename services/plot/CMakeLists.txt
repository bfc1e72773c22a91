# servo-plot: PNG plots of servo MCAP traces through gnuplot. The library is also used by
# servo-experiment --plots.
add_library(servo_plot STATIC trace_data.cpp trace_plots.cpp gnuplot.cpp)
target_include_directories(servo_plot PUBLIC ${SERVO_SOURCE_DIR}/services)
target_link_libraries(servo_plot
  PUBLIC servo_wire servo_mcap_reader
  PRIVATE servo_warnings)

add_executable(servo-plot main.cpp)
target_link_libraries(servo-plot PRIVATE servo_plot servo_runtime CLI11::CLI11 servo_warnings)
