# A stand-in for franka_ros2's franka_msgs, reduced to the one service the interop tests
# serve: franka_example_controllers' CartesianImpedanceExampleController offers
# ~/set_cartesian_stiffness of this type. The package name must stay franka_msgs, so that
# the DDS type names (franka_msgs::srv::dds_::SetCartesianStiffness_Request_ / _Response_)
# are the ones the real controller and touch_locator use.
# srv/SetCartesianStiffness.srv is field for field the one of frankarobotics/franka_ros2
# (tags v3.4.0 and jazzy, franka_msgs/srv/SetCartesianStiffness.srv), the comments our own.
# Built for rclpy by tests/interop/setup.sh as msg/ is.
cmake_minimum_required(VERSION 3.10)
project(franka_msgs)

find_package(ament_cmake REQUIRED)
find_package(rosidl_default_generators REQUIRED)

rosidl_generate_interfaces(${PROJECT_NAME}
  "srv/SetCartesianStiffness.srv"
)

ament_export_dependencies(rosidl_default_runtime)
ament_package()
