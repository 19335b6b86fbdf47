# The isolated constrained-IK pool: worker processes that each run one Ipopt at a time, and the pool that
# feeds and supervises them. No DDS: the daemon links contimo::ipopt_pool; the tests build it on their own
# when the service is off.
add_executable(contimo-ipopt-worker src/worker_main.cpp src/protocol.cpp)
target_include_directories(contimo-ipopt-worker PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(contimo-ipopt-worker PRIVATE contimo::constrained nlohmann_json::nlohmann_json)
contimo_target_options(contimo-ipopt-worker)
install(TARGETS contimo-ipopt-worker RUNTIME DESTINATION bin)

add_library(contimo_ipopt_pool STATIC src/ipopt_pool.cpp src/protocol.cpp)
add_library(contimo::ipopt_pool ALIAS contimo_ipopt_pool)
target_include_directories(contimo_ipopt_pool PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
find_package(Threads REQUIRED)
# The pool itself never links Ipopt: only the worker does.
target_link_libraries(contimo_ipopt_pool PUBLIC contimo::constrained_types Threads::Threads
                                         PRIVATE nlohmann_json::nlohmann_json)
target_compile_definitions(contimo_ipopt_pool PRIVATE CONTIMO_IPOPT_WORKER_BUILD_PATH="$<TARGET_FILE:contimo-ipopt-worker>")
set_target_properties(contimo_ipopt_pool PROPERTIES POSITION_INDEPENDENT_CODE ON)
add_dependencies(contimo_ipopt_pool contimo-ipopt-worker)
contimo_target_options(contimo_ipopt_pool)
