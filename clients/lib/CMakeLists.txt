# contimo_client: the C++ client library of contimod (DDS).
add_library(contimo_client STATIC src/client.cpp src/client_constrained.cpp src/client_jobs.cpp src/client_plan.cpp
                           src/client_kinetostatic.cpp src/client_conversions.cpp src/client_calibration.cpp
                           src/client_design.cpp src/job_driver.cpp)
add_library(contimo::client ALIAS contimo_client)
target_include_directories(contimo_client PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include> $<INSTALL_INTERFACE:include>)
target_link_libraries(contimo_client PUBLIC contimo::wire contimo::solver contimo::kinetostatic)
# calibration.hpp hands out the calibration answers as JSON.
target_link_libraries(contimo_client PUBLIC nlohmann_json::nlohmann_json)
contimo_target_options(contimo_client)
