# touch_locator with fzi_compliance:
# FZI's cartesian_compliance_controller: targets on /cartesian_compliance_controller/target_frame in fr3_link0 (its robot_base_link must be fr3_link0), stiffness through its stiffness.trans_* / stiffness.rot_* parameters.
# Use: touch_locator node --ros-args --params-file config/controller_fzi_compliance.yaml
# (after config/touch_locator.yaml, for every other parameter). controller_name "" is the
# controller's usual node name; set it when yours runs under another name or namespace.
touch_locator:
  ros__parameters:
    controller: fzi_compliance
    controller_name: ""
    pose_source: joint_states
    force_sign: -1.0
