<?xml version="1.0"?>
<package format="3">
  <name>contimo</name>
  <version>0.2.0</version>
  <description>Interfaces of the contimo motion service's ROS 2 naming mode (contimod --ros2)</description>
  <maintainer email="contimo@localhost">contimo maintainers</maintainer>
  <license>see the contimo repository</license>
  <buildtool_depend>ament_cmake</buildtool_depend>
  <buildtool_depend>rosidl_default_generators</buildtool_depend>
  <exec_depend>rosidl_default_runtime</exec_depend>
  <member_of_group>rosidl_interface_packages</member_of_group>
  <export>
    <build_type>ament_cmake</build_type>
  </export>
</package>
