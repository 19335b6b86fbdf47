add_executable(contimo_kinetostatic_tests
  test_kinetostatic.cpp
  test_kinetostatic_physics.cpp
  test_kinetostatic_report.cpp
  test_loaded_plan.cpp
)
target_link_libraries(contimo_kinetostatic_tests PRIVATE contimo_kinetostatic_internal contimo_test_robots GTest::gmock GTest::gtest_main)
target_compile_definitions(contimo_kinetostatic_tests PRIVATE CONTIMO_SOURCE_ROBOT_DIR="${CONTIMO_SOURCE_ROBOT_DIR}")
contimo_target_options(contimo_kinetostatic_tests)
gtest_discover_tests(contimo_kinetostatic_tests PROPERTIES LABELS "kinetostatic" DISCOVERY_TIMEOUT 30)

if(CONTIMO_BUILD_BENCHMARKS)
  find_package(benchmark REQUIRED)
  add_executable(contimo_kinetostatic_bench bench_kinetostatic.cpp)
  target_link_libraries(contimo_kinetostatic_bench PRIVATE contimo_kinetostatic_internal contimo_test_allocations contimo_bench_main)
  target_compile_definitions(contimo_kinetostatic_bench PRIVATE CONTIMO_SOURCE_ROBOT_DIR="${CONTIMO_SOURCE_ROBOT_DIR}")
  contimo_target_options(contimo_kinetostatic_bench)
  add_test(NAME kinetostatic.bench_smoke COMMAND contimo_kinetostatic_bench --benchmark_min_time=0.01)
  set_tests_properties(kinetostatic.bench_smoke PROPERTIES LABELS "bench")
endif()

# The command-line tool with the kinetostatic model, run as a user would.
if(TARGET contimo)
  add_test(NAME cli.kinetostatic_ik_json COMMAND contimo --local ik --robot cdr --position 0.075,0,-0.175
           --model kinetostatic --load 0,0,-9.81 --json)
  set_tests_properties(cli.kinetostatic_ik_json PROPERTIES PASS_REGULAR_EXPRESSION "\"model\":\"kinetostatic\".*\"status\":\"ok\".*\"tip_wrench\"")
  # Over the daemon (test_e2e_kinetostatic compares it with --local); with no daemon: a clear error, not a stall.
  if(CONTIMO_BUILD_SERVICE)
    # Domain 9: no test starts a daemon there (tests/service/support/daemon.hpp, empty_domain()).
    add_test(NAME cli.kinetostatic_without_daemon COMMAND contimo --domain 9 --timeout 0.5 ik --robot cdr
             --position 0.075,0,-0.175 --model kinetostatic)
    set_tests_properties(cli.kinetostatic_without_daemon PROPERTIES PASS_REGULAR_EXPRESSION "contimod: timeout" TIMEOUT 20)
  else()
    add_test(NAME cli.kinetostatic_without_daemon COMMAND contimo ik --robot cdr --position 0.075,0,-0.175
             --model kinetostatic)
    set_tests_properties(cli.kinetostatic_without_daemon PROPERTIES PASS_REGULAR_EXPRESSION "not available in this build")
  endif()
  add_test(NAME cli.kinetostatic_plan_json COMMAND contimo --local plan --robot cdr --line 0.05,0,-0.2:0.08,0.02,-0.19
           --model kinetostatic --load 0,0,-9.81 --json)
  set_tests_properties(cli.kinetostatic_plan_json PROPERTIES PASS_REGULAR_EXPRESSION "\"samples\":\\[{.*\"status\":\"ok\"")
  add_test(NAME cli.plan_load_needs_kinetostatic COMMAND contimo --local plan --robot cdr --line 0.05,0,-0.2:0.08,0.02,-0.19
           --load 0,0,-9.81)
  set_tests_properties(cli.plan_load_needs_kinetostatic PROPERTIES PASS_REGULAR_EXPRESSION "need --model kinetostatic")
  add_test(NAME cli.load_needs_kinetostatic COMMAND contimo --local ik --robot cdr --position 0.075,0,-0.175 --load 0,0,-9.81)
  set_tests_properties(cli.load_needs_kinetostatic PROPERTIES PASS_REGULAR_EXPRESSION "need --model kinetostatic")
  add_test(NAME cli.kinetostatic_planar_invalid COMMAND contimo --local ik --robot planar --pose 0,0,0 --model kinetostatic)
  set_tests_properties(cli.kinetostatic_planar_invalid PROPERTIES PASS_REGULAR_EXPRESSION "CDR only")
  set_tests_properties(cli.kinetostatic_ik_json cli.kinetostatic_without_daemon cli.load_needs_kinetostatic
                       cli.kinetostatic_planar_invalid cli.kinetostatic_plan_json cli.plan_load_needs_kinetostatic
                       PROPERTIES LABELS "kinetostatic;cli")
endif()
