add_executable(contimo_trajectory_tests test_trapezoid.cpp test_planner.cpp test_scheduler.cpp)
target_sources(contimo_trajectory_tests PRIVATE test_motion_spec_json.cpp test_planner_bounds.cpp)  # spec JSON round trip, wire-size specs
target_link_libraries(contimo_trajectory_tests PRIVATE contimo::trajectory contimo_pnp contimo_test_robots GTest::gmock GTest::gtest_main)
target_compile_definitions(contimo_trajectory_tests PRIVATE CONTIMO_SOURCE_ROBOT_DIR="${CONTIMO_SOURCE_ROBOT_DIR}")
if(TARGET contimo_workspace)  # plans refused at the CDR's structural interferences (the constrained folder's)
  target_sources(contimo_trajectory_tests PRIVATE test_plan_interference.cpp)
  target_link_libraries(contimo_trajectory_tests PRIVATE contimo::workspace)
endif()
contimo_target_options(contimo_trajectory_tests)
gtest_discover_tests(contimo_trajectory_tests PROPERTIES LABELS "trajectory" DISCOVERY_TIMEOUT 30)

if(CONTIMO_BUILD_BENCHMARKS)
  find_package(benchmark REQUIRED)
  add_executable(contimo_trajectory_bench bench_trajectory.cpp)
  target_link_libraries(contimo_trajectory_bench PRIVATE contimo::trajectory contimo_bench_main)
  target_compile_definitions(contimo_trajectory_bench PRIVATE CONTIMO_SOURCE_ROBOT_DIR="${CONTIMO_SOURCE_ROBOT_DIR}")
  contimo_target_options(contimo_trajectory_bench)
  add_test(NAME bench.trajectory_smoke COMMAND contimo_trajectory_bench --benchmark_min_time=0.01)
  set_tests_properties(bench.trajectory_smoke PROPERTIES LABELS "bench")
endif()

# contimo plan, run as a user would.
add_test(NAME cli.plan_circle_json COMMAND contimo --local plan --robot planar --circle 0,0,0.05 --v-max 0.05 --a-max 0.25 --json)
set_tests_properties(cli.plan_circle_json PROPERTIES PASS_REGULAR_EXPRESSION "\"status\":\"ok\"")
add_test(NAME cli.plan_refuses_singular_path COMMAND contimo --local plan --robot planar --line 0,0,-0.5:-0.09,0,-0.5)
set_tests_properties(cli.plan_refuses_singular_path PROPERTIES PASS_REGULAR_EXPRESSION "singular at sample [0-9]+")
add_test(NAME cli.plan_writes_plot COMMAND contimo --local plan --robot cdr --pick-and-place -0.1,0,-0.225:0.1,0.05,-0.225
         --v-max 0.4 --a-max 4 --plot ${CMAKE_CURRENT_BINARY_DIR}/pick_and_place.svg)
set_tests_properties(cli.plan_writes_plot PROPERTIES PASS_REGULAR_EXPRESSION "plot written to")
add_test(NAME cli.pick_and_place_example COMMAND contimo-pick-and-place --local)
set_tests_properties(cli.pick_and_place_example PROPERTIES PASS_REGULAR_EXPRESSION "total cycle time [0-9.]+ s, 1 refused")
set_tests_properties(cli.plan_circle_json cli.plan_refuses_singular_path cli.plan_writes_plot cli.pick_and_place_example
                     PROPERTIES LABELS "cli")
