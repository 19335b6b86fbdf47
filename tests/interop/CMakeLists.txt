# Vendor interop: contimo-cyclone (Cyclone DDS, C) against a real contimod on a feature-test domain (160..229),
# its answers compared with `contimo --local --json`, and the same under the daemon's ROS 2 names (test_ros2.cpp:
# contimod --ros2, a Fast DDS caller beside). Label interop; ~15 s.
add_executable(test_interop_cyclone test_cyclone.cpp test_ros2.cpp ${CMAKE_SOURCE_DIR}/tests/service/support/asan_options.cpp)
target_include_directories(test_interop_cyclone PRIVATE ${CMAKE_SOURCE_DIR}/tests/service)
target_link_libraries(test_interop_cyclone PRIVATE contimo::client nlohmann_json::nlohmann_json GTest::gtest_main)
target_compile_definitions(test_interop_cyclone PRIVATE CONTIMOD_PATH="$<TARGET_FILE:contimod>"
                           CYCLONE_CLIENT_PATH="$<TARGET_FILE:contimo-cyclone>"
                           CONTIMO_CLI_PATH="$<TARGET_FILE:contimo>"
                           INTEROP_SPEC="${CMAKE_CURRENT_SOURCE_DIR}/pick_and_place.json")
add_dependencies(test_interop_cyclone contimod contimo contimo-cyclone)
contimo_target_options(test_interop_cyclone)
gtest_discover_tests(test_interop_cyclone DISCOVERY_TIMEOUT 30 PROPERTIES LABELS "interop;service" TIMEOUT 60)
