# contimo_client: the C++ client library of contimod (DDS).
add_library(contimo_client STATIC src/client.cpp src/client_constrained.cpp src/client_jobs.cpp src/client_plan.cpp
                           src/client_kinetostatic.cpp src/client_conversions.cpp)
add_library(contimo::client ALIAS contimo_client)
target_include_directories(contimo_client PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(contimo_client PUBLIC contimo::wire contimo::solver contimo::kinetostatic)
contimo_target_options(contimo_client)
