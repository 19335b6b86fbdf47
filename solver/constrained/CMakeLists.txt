# Workspace analysis (pure C++) and constrained IK (Ipopt, behind internal headers). No DDS.
find_package(PkgConfig REQUIRED)
pkg_check_modules(IPOPT REQUIRED IMPORTED_TARGET ipopt)

add_library(contimo_workspace src/workspace.cpp src/cdr_cells.cpp src/workspace_output.cpp src/tube_clearance.cpp src/design_study.cpp)
add_library(contimo::workspace ALIAS contimo_workspace)
target_include_directories(contimo_workspace PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include> $<INSTALL_INTERFACE:include>
                                             PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
# The internal headers only while building (an installed static library names its private dependencies).
target_link_libraries(contimo_workspace PUBLIC contimo::solver PRIVATE $<BUILD_INTERFACE:contimo_solver_internal>)
set_target_properties(contimo_workspace PROPERTIES POSITION_INDEPENDENT_CODE ON)
contimo_target_options(contimo_workspace)
find_package(Threads REQUIRED)
target_link_libraries(contimo_workspace PRIVATE Threads::Threads)
# Plans check every sample against the CDR's structural interferences (solver/trajectory/src/planner.cpp). A
# developer build without this folder (CONTIMO_SKIP_FEATURES) plans without that check.
if(TARGET contimo_trajectory)
  target_link_libraries(contimo_trajectory PRIVATE contimo::workspace)
  target_compile_definitions(contimo_trajectory PRIVATE CONTIMO_PLAN_INTERFERENCE=1)
endif()

# The constrained IK's request and result types (header only, no Ipopt): for the daemon's Ipopt pool, which
# passes them to its worker processes and never solves in its own.
add_library(contimo_constrained_types INTERFACE)
add_library(contimo::constrained_types ALIAS contimo_constrained_types)
target_include_directories(contimo_constrained_types INTERFACE $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
                                                              $<INSTALL_INTERFACE:include>)
target_link_libraries(contimo_constrained_types INTERFACE contimo::solver)

add_library(contimo_constrained src/constrained_ik.cpp src/cdr_nlp.cpp src/planar_nlp.cpp src/ipopt_runner.cpp
                               src/ipopt_process.cpp)  # linked only by programs that call configure_ipopt_process()
add_library(contimo::constrained ALIAS contimo_constrained)
target_include_directories(contimo_constrained PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include> $<INSTALL_INTERFACE:include>
                                               PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(contimo_constrained PUBLIC contimo::solver contimo::workspace
                                          PRIVATE $<BUILD_INTERFACE:contimo_solver_internal> PkgConfig::IPOPT)
set_target_properties(contimo_constrained PROPERTIES POSITION_INDEPENDENT_CODE ON)
contimo_target_options(contimo_constrained)

# Internal headers (the Ipopt adapter, the formulations) for this library's own tests and benchmarks.
add_library(contimo_constrained_internal INTERFACE)
target_include_directories(contimo_constrained_internal INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(contimo_constrained_internal INTERFACE contimo_constrained contimo_solver_internal PkgConfig::IPOPT)

# The planar paper's alpha-shape workspace (CGAL, header-only; Debian libcgal-dev). Its own library so that only
# the design command and its tests compile CGAL.
find_package(CGAL REQUIRED)
add_library(contimo_planar_alpha src/planar_alpha_workspace.cpp)
add_library(contimo::planar_alpha ALIAS contimo_planar_alpha)
target_include_directories(contimo_planar_alpha PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include> $<INSTALL_INTERFACE:include>)
target_link_libraries(contimo_planar_alpha PUBLIC contimo::workspace PRIVATE $<BUILD_INTERFACE:contimo_solver_internal> CGAL::CGAL)
set_target_properties(contimo_planar_alpha PROPERTIES POSITION_INDEPENDENT_CODE ON)
contimo_target_options(contimo_planar_alpha)
