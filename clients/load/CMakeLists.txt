add_executable(contimo-load main.cpp one_shot.cpp)
target_link_libraries(contimo-load PRIVATE contimo::client contimo::constrained CLI11::CLI11 nlohmann_json::nlohmann_json)
contimo_target_options(contimo-load)
install(TARGETS contimo-load RUNTIME DESTINATION bin)
