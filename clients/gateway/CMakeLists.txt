# contimo-gateway: HTTP (cpp-httplib, Debian libcpp-httplib-dev) in front of contimod, through the client library.
# The page in www/ is served as committed (no build step); installed beside the program.
find_package(Threads REQUIRED)
add_executable(contimo-gateway main.cpp gateway.cpp api_solve.cpp api_jobs.cpp api_live.cpp requests.cpp metrics.cpp
               status_watch.cpp job_table.cpp)
target_link_libraries(contimo-gateway PRIVATE PkgConfig::CPPHTTPLIB contimo::client contimo::json_output contimo::status_json contimo::calibration
                      CLI11::CLI11 nlohmann_json::nlohmann_json Threads::Threads)
# contimo::calibration is here for the backlash estimate only (eq. 10); Ceres, which it links, is not needed.
target_link_options(contimo-gateway PRIVATE -Wl,--as-needed)
target_compile_definitions(contimo-gateway PRIVATE CONTIMO_GATEWAY_WWW_DIR="${CMAKE_CURRENT_SOURCE_DIR}/www")
contimo_target_options(contimo-gateway)
install(TARGETS contimo-gateway RUNTIME DESTINATION bin)
install(DIRECTORY www/ DESTINATION share/contimo/gateway/www)
