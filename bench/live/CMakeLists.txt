# The per-sample cost of servo-foxglove's pure parts (common/live); the server itself beside
# servo-node is foxglove_bench.sh's.
add_executable(bench_live bench_live.cpp)
target_link_libraries(bench_live PRIVATE servo_live servo_cdr benchmark::benchmark servo_warnings)
install(TARGETS bench_live RUNTIME DESTINATION bin)
