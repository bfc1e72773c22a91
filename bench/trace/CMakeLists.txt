# Throughput of the MCAP trace path: the writer alone and the full recorder.
add_executable(bench_trace bench_trace.cpp)
target_link_libraries(bench_trace PRIVATE servo_trace benchmark::benchmark servo_warnings)
install(TARGETS bench_trace RUNTIME DESTINATION bin)
