# Load-aware kinetostatic model of the CDR (Cosserat rods, shooting). No DDS, no logging.
add_library(contimo_kinetostatic
  src/kinetostatic_model.cpp
  src/kinetostatic_solver.cpp
)
add_library(contimo::kinetostatic ALIAS contimo_kinetostatic)
target_include_directories(contimo_kinetostatic
  PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include> $<INSTALL_INTERFACE:include>
  PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(contimo_kinetostatic PUBLIC contimo::solver)
# Plans under a constant payload (loaded_robot_model.cpp) need the trajectory library.
if(TARGET contimo::trajectory)
  target_sources(contimo_kinetostatic PRIVATE src/loaded_robot_model.cpp)
  target_link_libraries(contimo_kinetostatic PUBLIC contimo::trajectory)
endif()
set_target_properties(contimo_kinetostatic PROPERTIES POSITION_INDEPENDENT_CODE ON)
contimo_target_options(contimo_kinetostatic)
# Internal headers for the feature's own tests.
add_library(contimo_kinetostatic_internal INTERFACE)
target_include_directories(contimo_kinetostatic_internal INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(contimo_kinetostatic_internal INTERFACE contimo_kinetostatic)
