# The wire format, pinned: golden CDR bytes of representative requests, replies and a status sample
# (golden/*.hex, written once by contimo_make_wire_golden from golden_messages.cpp and committed). test_wire_golden
# checks today's types read them as the same messages and write the same bytes; the service test
# test_wire_compat (tests/service) sends the golden requests to a real contimod, as a client built before a
# change would, and decodes its replies.
add_library(contimo_wire_golden STATIC golden_messages.cpp)
target_include_directories(contimo_wire_golden PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(contimo_wire_golden PUBLIC contimo::idl)
contimo_target_options(contimo_wire_golden)

add_executable(contimo_make_wire_golden make_golden.cpp)
target_link_libraries(contimo_make_wire_golden PRIVATE contimo_wire_golden)
contimo_target_options(contimo_make_wire_golden)

add_executable(test_wire_golden test_wire_golden.cpp)
target_link_libraries(test_wire_golden PRIVATE contimo_wire_golden contimo::client GTest::gtest_main)
target_compile_definitions(test_wire_golden PRIVATE CONTIMO_WIRE_GOLDEN_DIR="${CMAKE_CURRENT_SOURCE_DIR}/golden")
contimo_target_options(test_wire_golden)
gtest_discover_tests(test_wire_golden DISCOVERY_TIMEOUT 30 PROPERTIES LABELS wire TIMEOUT 30)

# client.hpp stays free of the generated types: preprocessed with every include folder its users get (the
# generated one too, so an include of contimo.h would resolve and be seen).
add_test(NAME wire.ClientHeaderNamesNoIdlType
         COMMAND ${CMAKE_COMMAND} -DCXX=${CMAKE_CXX_COMPILER}
                 "-DINCLUDES=$<JOIN:$<TARGET_PROPERTY:contimo_client,INCLUDE_DIRECTORIES>,|>"
                 -DSOURCE=${CMAKE_CURRENT_SOURCE_DIR}/client_header_only.cpp
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/check_client_header.cmake)
set_tests_properties(wire.ClientHeaderNamesNoIdlType PROPERTIES LABELS wire TIMEOUT 60)

# contimod --ros2: the .msg/.srv files against idl/ros2/contimo_ros2.idl, the ROS 2 type names, the Ik_Request_
# guard and the ROS 2 <-> service type mapping. No DDS traffic; well under a second.
add_executable(test_ros2_interfaces test_ros2_interfaces.cpp)
target_link_libraries(test_ros2_interfaces PRIVATE contimo::wire GTest::gtest_main)
target_compile_definitions(test_ros2_interfaces PRIVATE CONTIMO_ROS2_IDL_DIR="${CMAKE_SOURCE_DIR}/idl/ros2")
contimo_target_options(test_ros2_interfaces)
gtest_discover_tests(test_ros2_interfaces DISCOVERY_TIMEOUT 30 PROPERTIES LABELS wire TIMEOUT 30)
