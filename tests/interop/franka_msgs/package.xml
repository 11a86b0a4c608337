<?xml version="1.0"?>
<?xml-model href="http://download.ros.org/schema/package_format3.xsd" schematypens="http://www.w3.org/2001/XMLSchema"?>
<package format="3">
  <name>franka_msgs</name>
  <version>3.4.0</version>
  <description>Test stand-in for franka_ros2's franka_msgs: only srv/SetCartesianStiffness, as franka_ros2 v3.4.0 defines it, for the interop tests' rclpy controller stand-ins.</description>
  <maintainer email="maintainers@example.com">touch_locator maintainers</maintainer>
  <license>Apache-2.0</license>

  <buildtool_depend>ament_cmake</buildtool_depend>
  <buildtool_depend>rosidl_default_generators</buildtool_depend>

  <exec_depend>rosidl_default_runtime</exec_depend>

  <member_of_group>rosidl_interface_packages</member_of_group>

  <export>
    <build_type>ament_cmake</build_type>
  </export>
</package>
