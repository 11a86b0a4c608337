<?xml version="1.0"?>
<?xml-model href="http://download.ros.org/schema/package_format3.xsd" schematypens="http://www.w3.org/2001/XMLSchema"?>
<package format="3">
  <name>touch_locator</name>
  <version>0.1.0</version>
  <description>Find a hole by touch: map registration from contact heights (Nemec et al. 2025) as a ROS 2 node for the Franka FR3.</description>
  <maintainer email="maintainers@example.com">touch_locator maintainers</maintainer>
  <license>Apache-2.0</license>

  <!-- Built by colcon-ros-cargo (`cargo ament-build`). A pure Rust node (ros2-client on
       RustDDS): it needs no ROS crate nor ROS library to build, so there is no build_depend.
       Its interfaces come from touch_locator_msgs, which a ROS 2 peer needs to talk to it. -->
  <exec_depend>touch_locator_msgs</exec_depend>

  <export>
    <build_type>ament_cargo</build_type>
  </export>
</package>
