find_package(benchmark REQUIRED)
add_executable(contimo_bench bench_kinematics.cpp)
target_link_libraries(contimo_bench PRIVATE contimo::solver contimo_test_allocations contimo_bench_main)
target_compile_definitions(contimo_bench PRIVATE CONTIMO_SOURCE_ROBOT_DIR="${CONTIMO_SOURCE_ROBOT_DIR}")
contimo_target_options(contimo_bench)
# A short smoke run keeps the benchmark binary working; real figures come from a full run (README).
add_test(NAME bench.smoke COMMAND contimo_bench --benchmark_min_time=0.01)
set_tests_properties(bench.smoke PROPERTIES LABELS "bench")
