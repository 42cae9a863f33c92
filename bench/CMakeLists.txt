# Benchmarks: added by the modules that have them.

# Clip evaluation: a sampled primitive and the ten-layer throw-like expression (figure 5-3).
add_executable(shaker_bench_clip clip_bench.cc)
target_link_libraries(shaker_bench_clip PRIVATE shaker_clip shaker_clip_fixtures benchmark::benchmark)
