# touch_locator with crisp:
# utiasDSL's crisp_controllers CartesianController: targets on target_pose in the controller's namespace (depth 1; it ignores them while the topic has more than one publisher), stiffness through its task.k_pos_* / task.k_rot_* parameters.
# Use: touch_locator node --ros-args --params-file config/controller_crisp.yaml
# (after config/touch_locator.yaml, for every other parameter). controller_name "" is the
# controller's usual node name; set it when yours runs under another name or namespace.
touch_locator:
  ros__parameters:
    controller: crisp
    controller_name: ""
    pose_source: joint_states
    force_sign: -1.0
