add_executable(contimo_kinetostatic_tests
  test_kinetostatic.cpp
  test_kinetostatic_physics.cpp
  test_kinetostatic_report.cpp
)
target_link_libraries(contimo_kinetostatic_tests PRIVATE contimo_kinetostatic_internal GTest::gmock GTest::gtest_main)
target_compile_definitions(contimo_kinetostatic_tests PRIVATE CONTIMO_SOURCE_ROBOT_DIR="${CONTIMO_SOURCE_ROBOT_DIR}")
contimo_target_options(contimo_kinetostatic_tests)
gtest_discover_tests(contimo_kinetostatic_tests PROPERTIES LABELS "kinetostatic" DISCOVERY_TIMEOUT 30)

if(CONTIMO_BUILD_BENCHMARKS)
  find_package(benchmark REQUIRED)
  add_executable(contimo_kinetostatic_bench bench_kinetostatic.cpp)
  target_link_libraries(contimo_kinetostatic_bench PRIVATE contimo::kinetostatic benchmark::benchmark)
  target_compile_definitions(contimo_kinetostatic_bench PRIVATE CONTIMO_SOURCE_ROBOT_DIR="${CONTIMO_SOURCE_ROBOT_DIR}")
  contimo_target_options(contimo_kinetostatic_bench)
  target_compile_options(contimo_kinetostatic_bench PRIVATE -Wno-mismatched-new-delete)
  add_test(NAME kinetostatic.bench_smoke COMMAND contimo_kinetostatic_bench --benchmark_min_time=0.01)
  set_tests_properties(kinetostatic.bench_smoke PROPERTIES LABELS "bench")
endif()
