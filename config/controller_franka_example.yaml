# touch_locator with franka_example:
# franka_ros2's CartesianImpedanceExampleController (jazzy): targets on /cartesian_impedance_example_controller/equilibrium_pose, stiffness through its set_cartesian_stiffness service. Remove its demo motion (updateMotionTarget) first: as shipped it overwrites the target every cycle.
# Use: touch_locator node --ros-args --params-file config/controller_franka_example.yaml
# (after config/touch_locator.yaml, for every other parameter). controller_name "" is the
# controller's usual node name; set it when yours runs under another name or namespace.
touch_locator:
  ros__parameters:
    controller: franka_example
    controller_name: ""
    pose_source: joint_states
    force_sign: -1.0
