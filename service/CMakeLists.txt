# contimo_service_core: the request path without DDS entities (unit-tested with a fake transport): the engine,
# its lanes and one handler per operation (core/handlers/). Constrained IK goes to the Ipopt pool's worker
# processes (handlers/constrained.cpp); jobs run on threads of their own (jobs.cpp). Neither links Ipopt: the
# daemon cannot run it in-process.
add_library(contimo_service_core STATIC
  core/engine.cpp core/lane.cpp core/metrics.cpp core/robot_set.cpp core/robot_snapshots.cpp core/jobs.cpp
  core/handlers/handler_table.cpp core/handlers/ping.cpp core/handlers/describe.cpp core/handlers/kinematics.cpp
  core/handlers/kinetostatic.cpp core/handlers/constrained.cpp core/handlers/plan.cpp core/handlers/jobs.cpp
  core/handlers/evaluate.cpp
  core/jobs/make_job.cpp core/jobs/workspace_job.cpp core/jobs/calibrate_job.cpp core/jobs/backlash_job.cpp
  core/jobs/design_job.cpp)
target_include_directories(contimo_service_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/core/include)
# contimo::calibration: Ceres and the accuracy figures, no Ipopt. contimo::planar_alpha: the design job's
# alpha-shape method (CGAL).
target_link_libraries(contimo_service_core PUBLIC contimo::wire contimo::ipopt_pool contimo::workspace contimo::calibration
                                           contimo::planar_alpha
                                           PRIVATE nlohmann_json::nlohmann_json)
contimo_target_options(contimo_service_core)

# contimod: the daemon.
add_library(contimo_daemon STATIC daemon/dds_service.cpp daemon/reply_router.cpp daemon/announcer.cpp daemon/ros2_bridge.cpp
                           daemon/json_log.cpp daemon/sd_notify.cpp
                           daemon/dds_log.cpp)
target_include_directories(contimo_daemon PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/daemon)
target_link_libraries(contimo_daemon PUBLIC contimo_service_core spdlog::spdlog)
contimo_target_options(contimo_daemon)

add_executable(contimod daemon/main.cpp)
target_link_libraries(contimod PRIVATE contimo_daemon CLI11::CLI11)
contimo_target_options(contimod)
install(TARGETS contimod RUNTIME DESTINATION bin)

add_subdirectory(ipopt_pool)
