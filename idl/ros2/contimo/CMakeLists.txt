# A ROS 2 interface package (colcon build) of contimod's ROS 2 naming mode. Not built by contimo's own build,
# which has no ROS 2; installed to share/contimo/ros2/contimo for a ROS 2 workspace to copy.
cmake_minimum_required(VERSION 3.16)
project(contimo)
find_package(ament_cmake REQUIRED)
find_package(rosidl_default_generators REQUIRED)
rosidl_generate_interfaces(${PROJECT_NAME} msg/OpCount.msg msg/OpLatency.msg msg/ServiceStatus.msg srv/Ik.srv)
ament_package()
