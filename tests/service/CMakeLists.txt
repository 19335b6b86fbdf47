# Service tests: the request path with a fake transport, and real processes over DDS on loopback.
add_executable(test_service_engine test_engine.cpp)
target_link_libraries(test_service_engine PRIVATE contimo_service_core GTest::gtest_main)
contimo_target_options(test_service_engine)
gtest_discover_tests(test_service_engine PROPERTIES LABELS service TIMEOUT 60 DISCOVERY_TIMEOUT 30)

add_executable(contimo_check_client check_client.cpp)
target_link_libraries(contimo_check_client PRIVATE contimo::client CLI11::CLI11)
contimo_target_options(contimo_check_client)

add_executable(test_service_e2e test_e2e.cpp)
target_link_libraries(test_service_e2e PRIVATE contimo::client GTest::gtest_main)
target_compile_definitions(test_service_e2e PRIVATE CONTIMOD_PATH="$<TARGET_FILE:contimod>"
                                                    CHECK_CLIENT_PATH="$<TARGET_FILE:contimo_check_client>")
add_dependencies(test_service_e2e contimod contimo_check_client)
contimo_target_options(test_service_e2e)
# Each test starts its own daemon on its own domain; RUN_SERIAL keeps the /dev/shm check meaningful.
gtest_discover_tests(test_service_e2e PROPERTIES LABELS service TIMEOUT 90 RUN_SERIAL TRUE DISCOVERY_TIMEOUT 30
                     ENVIRONMENT "TSAN_OPTIONS=suppressions=${CMAKE_CURRENT_SOURCE_DIR}/tsan.supp")
set_property(TARGET test_service_engine APPEND PROPERTY TSAN_SUPP ${CMAKE_CURRENT_SOURCE_DIR}/tsan.supp)
