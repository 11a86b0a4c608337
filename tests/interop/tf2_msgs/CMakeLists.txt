# A stand-in for ros2/geometry2's tf2_msgs, reduced to the one message the interop tests
# subscribe to: TFMessage, the type of /tf and /tf_static (no PyPI wheel carries tf2_msgs).
# The package name must stay tf2_msgs, so that the DDS type name
# (tf2_msgs::msg::dds_::TFMessage_) is the one tf2's broadcasters and touch_locator use.
# msg/TFMessage.msg has the layout of geometry2's tf2_msgs/msg/TFMessage.msg, the
# comments our own; its services and action are left out.
# Built for rclpy by tests/interop/setup.sh as msg/ is.
cmake_minimum_required(VERSION 3.10)
project(tf2_msgs)

find_package(ament_cmake REQUIRED)
find_package(rosidl_default_generators REQUIRED)
find_package(geometry_msgs REQUIRED)

rosidl_generate_interfaces(${PROJECT_NAME}
  "msg/TFMessage.msg"
  DEPENDENCIES geometry_msgs
)

ament_export_dependencies(rosidl_default_runtime)
ament_package()
