# Constrained IK, workspace analysis and the isolated Ipopt pool. Label: constrained.
# The pool has no DDS dependency, so it is built here when the service (which normally adds it) is off.
if(NOT TARGET contimo_ipopt_pool)
  add_subdirectory(${PROJECT_SOURCE_DIR}/service/ipopt_pool ${CMAKE_BINARY_DIR}/ipopt_pool_standalone)
endif()

add_executable(contimo_constrained_tests
  test_nlp_derivatives.cpp
  test_constrained_ik.cpp
  test_workspace.cpp
  test_cdr_interference.cpp
  test_design_study.cpp
  test_planar_alpha.cpp
  test_workspace_fast.cpp
)
target_link_libraries(contimo_constrained_tests PRIVATE contimo_constrained_internal contimo::planar_alpha GTest::gmock GTest::gtest_main)
target_compile_definitions(contimo_constrained_tests PRIVATE CONTIMO_SOURCE_ROBOT_DIR="${CONTIMO_SOURCE_ROBOT_DIR}")
contimo_target_options(contimo_constrained_tests)
gtest_discover_tests(contimo_constrained_tests PROPERTIES LABELS "constrained" DISCOVERY_TIMEOUT 30)

# The pool's tests never run Ipopt in their own process: every solve goes to a worker process.
add_executable(contimo_ipopt_pool_tests test_ipopt_pool.cpp)
target_link_libraries(contimo_ipopt_pool_tests PRIVATE contimo::ipopt_pool GTest::gmock GTest::gtest_main)
target_compile_definitions(contimo_ipopt_pool_tests PRIVATE CONTIMO_SOURCE_ROBOT_DIR="${CONTIMO_SOURCE_ROBOT_DIR}")
add_dependencies(contimo_ipopt_pool_tests contimo-ipopt-worker)
contimo_target_options(contimo_ipopt_pool_tests)
# Under ASan an injected SIGSEGV would be caught by ASan's handler and turned into exit status 1; the pool must
# see the worker die by the signal, as it does in a plain build (handle_segv=0 is ignored without ASan).
# RUN_SERIAL: each test runs 2-6 worker processes; beside another such test under ASan (where MUMPS's work arrays
# are fresh mmaps, ~0.5 s per solve) their solves on 2 cores missed the tests' deadlines.
gtest_discover_tests(contimo_ipopt_pool_tests DISCOVERY_TIMEOUT 30
                     PROPERTIES LABELS "constrained" RUN_SERIAL TRUE ENVIRONMENT "ASAN_OPTIONS=handle_segv=0")

if(CONTIMO_BUILD_BENCHMARKS)
  find_package(benchmark REQUIRED)
  add_executable(contimo_constrained_bench bench_constrained.cpp)
  target_link_libraries(contimo_constrained_bench PRIVATE contimo_constrained_internal contimo::ipopt_pool contimo_bench_main)
  target_compile_definitions(contimo_constrained_bench PRIVATE CONTIMO_SOURCE_ROBOT_DIR="${CONTIMO_SOURCE_ROBOT_DIR}")
  contimo_target_options(contimo_constrained_bench)
  add_test(NAME constrained.bench_smoke COMMAND contimo_constrained_bench --benchmark_min_time=0.01
           --benchmark_filter=Constrained|Baseline|CdrDesignCells)
  set_tests_properties(constrained.bench_smoke PROPERTIES LABELS "bench")
endif()

# contimo --local, run as a user would.
add_test(NAME cli.workspace_planar COMMAND contimo --local workspace --robot planar --resolution 0.004 --json)
set_tests_properties(cli.workspace_planar PROPERTIES PASS_REGULAR_EXPRESSION "\"area_mm2\"" LABELS "constrained;cli")
add_test(NAME cli.ik_constrained_nearest COMMAND contimo --local ik --robot cdr --position 0.4,0,-0.175 --constrained always --json)
set_tests_properties(cli.ik_constrained_nearest PROPERTIES PASS_REGULAR_EXPRESSION "\"status\":\"nearest_feasible\"" LABELS "constrained;cli")
add_test(NAME cli.design_cdr_coarse COMMAND contimo --local design --robot cdr --sweep alpha=60:80:10
         --sweep L=0.05:0.07:0.01 --resolution 0.03 --json)
set_tests_properties(cli.design_cdr_coarse PROPERTIES
  PASS_REGULAR_EXPRESSION "\"designs\":\\[\\{\"L\":0\\.05,\"alpha\":1\\.04719[0-9]*,\"volume\":[0-9.e-]+\\}.*\"optimum\":\\{\"L\""
  LABELS "constrained;cli")
add_test(NAME cli.design_planar_coarse COMMAND contimo --local design --robot planar --sweep r_base=0.25:0.30:0.025
         --resolution 0.005 --json)
set_tests_properties(cli.design_planar_coarse PROPERTIES
  PASS_REGULAR_EXPRESSION "\"designs\":\\[\\{\"area\":0\\.0[0-9]+,\"r_base\":0\\.25\\}.*\"optimum\":\\{\"area\""
  LABELS "constrained;cli")
add_test(NAME cli.design_planar_alpha COMMAND contimo --local design --robot planar --sweep r_base=0.285:0.285:0.005
         --method alpha --alpha 0.01 --json)
set_tests_properties(cli.design_planar_alpha PROPERTIES
  PASS_REGULAR_EXPRESSION "\"designs\":\\[\\{\"area\":0\\.02[0-9]+,\"r_base\":0\\.285\\}.*\"method\":\"alpha_shapes\""
  LABELS "constrained;cli")
add_test(NAME cli.design_alpha_is_planar COMMAND contimo --local design --robot cdr --sweep alpha=60:60:1 --method alpha)
set_tests_properties(cli.design_alpha_is_planar PROPERTIES
  PASS_REGULAR_EXPRESSION "--method alpha is for the planar robot" LABELS "constrained;cli")
add_test(NAME cli.design_unknown_parameter COMMAND contimo --local design --robot cdr --sweep beta=1:2:1)
set_tests_properties(cli.design_unknown_parameter PROPERTIES
  PASS_REGULAR_EXPRESSION "unknown design parameter 'beta'" LABELS "constrained;cli")
