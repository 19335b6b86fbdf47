# contimo-gateway end to end (HTTP against a real contimod), each test in a process of its own on that process's
# feature_domain() (support/daemon.hpp, 160..229); the gateway picks its own port (--listen 127.0.0.1:0).
add_executable(test_gateway_e2e test_gateway_e2e.cpp ${PROJECT_SOURCE_DIR}/tests/service/support/asan_options.cpp)
target_include_directories(test_gateway_e2e PRIVATE ${PROJECT_SOURCE_DIR}/tests/service)
target_link_libraries(test_gateway_e2e PRIVATE PkgConfig::CPPHTTPLIB contimo::client nlohmann_json::nlohmann_json GTest::gtest_main)
target_compile_definitions(test_gateway_e2e PRIVATE CONTIMOD_PATH="$<TARGET_FILE:contimod>"
                           CONTIMO_GATEWAY_PATH="$<TARGET_FILE:contimo-gateway>" CONTIMO_CLI_PATH="$<TARGET_FILE:contimo>")
add_dependencies(test_gateway_e2e contimod contimo-gateway contimo)
contimo_target_options(test_gateway_e2e)
gtest_discover_tests(test_gateway_e2e DISCOVERY_TIMEOUT 30 PROPERTIES LABELS gateway TIMEOUT 90)

# The README's HTTP-vs-DDS ik round-trip figure (not a test: timings belong to a quiet machine).
add_executable(contimo_gateway_bench gateway_bench.cpp ${PROJECT_SOURCE_DIR}/tests/service/support/asan_options.cpp)
target_include_directories(contimo_gateway_bench PRIVATE ${PROJECT_SOURCE_DIR}/tests/service)
target_link_libraries(contimo_gateway_bench PRIVATE PkgConfig::CPPHTTPLIB contimo::client)
target_compile_definitions(contimo_gateway_bench PRIVATE CONTIMOD_PATH="$<TARGET_FILE:contimod>"
                           CONTIMO_GATEWAY_PATH="$<TARGET_FILE:contimo-gateway>")
add_dependencies(contimo_gateway_bench contimod contimo-gateway)
contimo_target_options(contimo_gateway_bench)
