# The stand-in of tf2_msgs' message: only TFMessage, with the fields (names, types, order)
# of ros2/geometry2's tf2_msgs/msg/TFMessage.msg, so the DDS type matches /tf and /tf_static.
geometry_msgs/TransformStamped[] transforms
