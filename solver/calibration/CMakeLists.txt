# Calibration and accuracy (issue 12): measurement files, the two-step planar calibration and the CDR's geometric
# calibration (Ceres), ISO 9283 evaluation, the backlash map, and a generator of synthetic data sets. No DDS.
find_package(Ceres REQUIRED)
add_library(contimo_calibration
  src/sha256.cpp
  src/measurements.cpp
  src/error_stats.cpp
  src/fit_report.cpp
  src/planar_step1.cpp
  src/planar_step2.cpp
  src/cdr_fit.cpp
  src/calibrate.cpp
  src/calibrated_file.cpp
  src/evaluation.cpp
  src/backlash.cpp
  src/sample.cpp
  src/calibration_report.cpp
)
add_library(contimo::calibration ALIAS contimo_calibration)
target_include_directories(contimo_calibration
  PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include> $<INSTALL_INTERFACE:include>
  PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
# The models' internal headers (PlanarModel::joint_m, arc functions) are shared, not copied.
# nlohmann_json is public: calibration_report.hpp hands out JSON.
target_link_libraries(contimo_calibration PUBLIC contimo::solver contimo::trajectory nlohmann_json::nlohmann_json
                      PRIVATE $<BUILD_INTERFACE:contimo_solver_internal> Ceres::ceres)
set_target_properties(contimo_calibration PROPERTIES POSITION_INDEPENDENT_CODE ON)
contimo_target_options(contimo_calibration)
# Internal headers for the feature's own tests.
add_library(contimo_calibration_internal INTERFACE)
target_include_directories(contimo_calibration_internal INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(contimo_calibration_internal INTERFACE contimo_calibration)
