add_library(contimo_cli_core STATIC format.cpp local_backend.cpp)
target_include_directories(contimo_cli_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(contimo_cli_core PUBLIC contimo::solver PRIVATE nlohmann_json::nlohmann_json)
contimo_target_options(contimo_cli_core)

add_executable(contimo main.cpp)
target_link_libraries(contimo PRIVATE contimo_cli_core CLI11::CLI11)
contimo_target_options(contimo)
install(TARGETS contimo RUNTIME DESTINATION bin)
