add_executable(contimo_calibration_tests
  test_measurements.cpp
  test_planar_calibration.cpp
  test_refusals.cpp
  test_evaluation.cpp
  test_backlash.cpp
  test_cdr_calibration.cpp
)
target_link_libraries(contimo_calibration_tests PRIVATE contimo_calibration_internal contimo_solver_internal contimo_test_robots
                      nlohmann_json::nlohmann_json GTest::gmock GTest::gtest_main)
target_compile_definitions(contimo_calibration_tests PRIVATE CONTIMO_SOURCE_ROBOT_DIR="${CONTIMO_SOURCE_ROBOT_DIR}")
contimo_target_options(contimo_calibration_tests)
gtest_discover_tests(contimo_calibration_tests PROPERTIES LABELS "calibration" DISCOVERY_TIMEOUT 30)

# The command line, end to end (generate -> calibrate -> evaluate -> ik on the calibrated file; refusals).
add_test(NAME cli.calibration_e2e
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli_e2e.sh $<TARGET_FILE:contimo> ${CMAKE_CURRENT_BINARY_DIR}/e2e)
add_test(NAME cli.backlash_map
         COMMAND contimo --local backlash --robot planar --steps-per-rev 2048 --min-steps 6,8,10 --resolution 0.004
                 --out ${CMAKE_CURRENT_BINARY_DIR}/backlash.csv)
set_tests_properties(cli.backlash_map PROPERTIES PASS_REGULAR_EXPRESSION "largest position error [0-9.]+ mm at")
add_test(NAME cli.backlash_needs_motors COMMAND contimo --local backlash --robot planar --out ${CMAKE_CURRENT_BINARY_DIR}/none.csv)
set_tests_properties(cli.backlash_needs_motors PROPERTIES PASS_REGULAR_EXPRESSION "has no motor parameters")
set_tests_properties(cli.calibration_e2e cli.backlash_map cli.backlash_needs_motors PROPERTIES LABELS "calibration;cli")

if(CONTIMO_BUILD_BENCHMARKS)
  find_package(benchmark REQUIRED)
  add_executable(contimo_calibration_bench bench_calibration.cpp)
  target_link_libraries(contimo_calibration_bench PRIVATE contimo::calibration contimo_bench_main)
  target_compile_definitions(contimo_calibration_bench PRIVATE CONTIMO_SOURCE_ROBOT_DIR="${CONTIMO_SOURCE_ROBOT_DIR}")
  contimo_target_options(contimo_calibration_bench)
  add_test(NAME bench.calibration_smoke COMMAND contimo_calibration_bench --benchmark_min_time=0.01)
  set_tests_properties(bench.calibration_smoke PROPERTIES LABELS "bench")
endif()
