# Trajectories: trapezoidal profiles, paths, sampling with checks. Pure C++ on the solver (no DDS).
add_library(contimo_trajectory
  src/trapezoid.cpp
  src/path.cpp
  src/planner.cpp
  src/motion_spec_json.cpp
)
add_library(contimo::trajectory ALIAS contimo_trajectory)
target_include_directories(contimo_trajectory PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
                                                     $<INSTALL_INTERFACE:include>)
target_link_libraries(contimo_trajectory PUBLIC contimo::solver PRIVATE nlohmann_json::nlohmann_json)
# The CDR's structural interference check of every sample comes from contimo::workspace, which the constrained
# folder defines after this one: it links it into this library (solver/constrained/CMakeLists.txt).
set_target_properties(contimo_trajectory PROPERTIES POSITION_INDEPENDENT_CODE ON)
contimo_target_options(contimo_trajectory)
