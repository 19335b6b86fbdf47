add_library(contimo_cli_core STATIC text_util.cpp format.cpp local_backend.cpp cmd_plan.cpp svg_plot.cpp svg_panel.cpp)
# The JSON it prints is contimo_json_output's (clients/common), shared with the HTTP gateway.
target_include_directories(contimo_cli_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(contimo_cli_core PUBLIC contimo::solver contimo::trajectory contimo::json_output contimo::text_input CLI11::CLI11
                                       PRIVATE nlohmann_json::nlohmann_json)
contimo_target_options(contimo_cli_core)
# Workspace and constrained-IK commands (cmd_workspace.cpp, cmd_constrained.cpp).
target_sources(contimo_cli_core PRIVATE cmd_workspace.cpp cmd_constrained.cpp local_solvers.cpp cmd_design.cpp)
target_link_libraries(contimo_cli_core PUBLIC contimo::constrained contimo::planar_alpha CLI11::CLI11 ${CMAKE_DL_LIBS})  # planar_alpha: design --method alpha

# Calibration and accuracy commands (cmd_calibration.cpp): calibrate, calibrate-sample, evaluate, backlash.
target_sources(contimo_cli_core PRIVATE cmd_calibration.cpp cmd_calibrate.cpp cmd_accuracy.cpp calib_svg.cpp stop_signal.cpp)
target_link_libraries(contimo_cli_core PUBLIC contimo::calibration)

# The Ipopt and Ceres solves of --local, loaded when one runs (local_solvers.hpp): contimo itself must not need
# their libraries, so it links with --as-needed (the feature libraries are static, their Ipopt and Ceres
# dependencies come along on the link line; a check in tests/deploy keeps them out of contimo's NEEDED list).
add_library(contimo_local_solvers MODULE local_solvers_module.cpp)
set_target_properties(contimo_local_solvers PROPERTIES OUTPUT_NAME contimo-local-solvers PREFIX lib)
target_include_directories(contimo_local_solvers PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(contimo_local_solvers PRIVATE contimo::constrained contimo::calibration)
target_link_options(contimo_local_solvers PRIVATE -Wl,--no-undefined)
contimo_target_options(contimo_local_solvers)
install(TARGETS contimo_local_solvers LIBRARY DESTINATION lib/contimo)

add_executable(contimo main.cpp)
target_link_libraries(contimo PRIVATE contimo_cli_core CLI11::CLI11)
target_link_options(contimo PRIVATE -Wl,--as-needed)
add_dependencies(contimo contimo_local_solvers)
contimo_target_options(contimo)
install(TARGETS contimo RUNTIME DESTINATION bin)
if(TARGET contimo::kinetostatic)
  # ik/fk --model kinetostatic: the load-aware CDR model; plan --model kinetostatic (local backend).
  target_sources(contimo PRIVATE cmd_kinetostatic.cpp)
  target_link_libraries(contimo PRIVATE contimo::kinetostatic nlohmann_json::nlohmann_json)
  target_compile_definitions(contimo PRIVATE CONTIMO_WITH_KINETOSTATIC)
  target_link_libraries(contimo_cli_core PUBLIC contimo::kinetostatic)
  target_compile_definitions(contimo_cli_core PRIVATE CONTIMO_WITH_KINETOSTATIC)
endif()
if(CONTIMO_BUILD_SERVICE)
  # Without --local, contimo asks contimod over DDS (the client library).
  target_sources(contimo PRIVATE dds_backend.cpp calibration_dds.cpp)
  target_link_libraries(contimo PRIVATE contimo::client contimo::status_json nlohmann_json::nlohmann_json)
  target_compile_definitions(contimo PRIVATE CONTIMO_WITH_DDS)
  if(TARGET contimo::kinetostatic)
    target_sources(contimo PRIVATE kinetostatic_dds.cpp)  # ik/fk --model kinetostatic over the daemon
  endif()
endif()
