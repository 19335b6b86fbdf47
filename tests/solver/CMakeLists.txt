add_executable(contimo_solver_tests
  test_robot_file.cpp
  test_kinematics_properties.cpp
  test_cdr.cpp
  test_planar.cpp
  test_golden_kinematics.cpp
)
target_link_libraries(contimo_solver_tests PRIVATE contimo_solver_internal contimo_test_robots nlohmann_json::nlohmann_json GTest::gmock GTest::gtest_main)
target_compile_definitions(contimo_solver_tests PRIVATE CONTIMO_SOURCE_ROBOT_DIR="${CONTIMO_SOURCE_ROBOT_DIR}")
contimo_target_options(contimo_solver_tests)
gtest_discover_tests(contimo_solver_tests PROPERTIES LABELS "solver" DISCOVERY_TIMEOUT 30)

# The tool that recorded golden_kinematics.inc (IK/FK answers of the shipped files, exact); rerun it only to
# record a deliberate change of the answers: contimo_golden_dump deploy/robots > tests/solver/golden_kinematics.inc
add_executable(contimo_golden_dump golden_dump.cpp)
target_link_libraries(contimo_golden_dump PRIVATE contimo_solver)
contimo_target_options(contimo_golden_dump)

# Zero allocations per solve: its own binary, because the counter replaces the global operator new.
add_executable(contimo_allocation_tests test_allocations.cpp)
target_link_libraries(contimo_allocation_tests PRIVATE contimo_solver contimo_test_allocations GTest::gtest_main)
target_compile_definitions(contimo_allocation_tests PRIVATE CONTIMO_SOURCE_ROBOT_DIR="${CONTIMO_SOURCE_ROBOT_DIR}")
contimo_target_options(contimo_allocation_tests)
gtest_discover_tests(contimo_allocation_tests PROPERTIES LABELS "solver" DISCOVERY_TIMEOUT 30)

# The command-line tool, run as a user would.
add_test(NAME cli.demo COMMAND contimo demo --local)
add_test(NAME cli.ik_json COMMAND contimo --local ik --robot cdr --position 0.075,0,-0.175 --json)
set_tests_properties(cli.ik_json PROPERTIES PASS_REGULAR_EXPRESSION "\"status\":\"ok\"")
add_test(NAME cli.unreachable_exits_nonzero COMMAND contimo --local ik --robot cdr --position 0,0,-2)
set_tests_properties(cli.unreachable_exits_nonzero PROPERTIES WILL_FAIL TRUE)
add_test(NAME cli.bad_number COMMAND contimo --local ik --robot cdr --position 0,zero,-0.2)
set_tests_properties(cli.bad_number PROPERTIES PASS_REGULAR_EXPRESSION "'zero' is not a number")
add_test(NAME cli.unknown_robot COMMAND contimo --local describe --robot hexapod)
set_tests_properties(cli.unknown_robot PROPERTIES PASS_REGULAR_EXPRESSION "unknown robot 'hexapod'")
set_tests_properties(cli.demo cli.ik_json cli.unreachable_exits_nonzero cli.bad_number cli.unknown_robot PROPERTIES LABELS "cli")
