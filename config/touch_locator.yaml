# Parameters of the touch_locator node, ROS 2 params-file format:
#   touch_locator node --ros-args --params-file config/touch_locator.yaml
# The key is the node's fully qualified name; for a node started with __ns:=/robot write
# `/robot/touch_locator:` (or `/**/touch_locator:` for any namespace).
# Every value below is the built-in default, generated from the parameter table
# (`touch_locator params > config/touch_locator.yaml`); ranges are checked on load and
# on `ros2 param set`.
touch_locator:
  ros__parameters:
    # Relative spread of the displacement length, fraction of ‖d‖ (the paper's "20" is 0.20). Range: [0, 1] of ‖d‖.
    sigma_d: 0.2
    # Number of displacement lengths sampled, N_d. Range: integer 1..=200.
    n_d: 20
    # Default probe-choice strategy of a goal (a goal's `strategy` field overrides it). Range: one of random, paper, probabilistic, informed, spiral, combined, robust.
    strategy: informed
    # Default touch budget of a goal (a goal's `max_touches` field overrides it). Range: integer 1..=100000.
    max_touches: 60
    # Force along the normal that counts as contact. Range: (0, 50] N.
    force_threshold: 3.0
    # Force that aborts the goal FORCE_LIMIT; must exceed force_threshold. Range: (0, 100] N.
    max_force: 15.0
    # Descent speed while probing. Range: (0, 0.05] m/s.
    approach_speed: 0.025
    # Speed of free moves above the object. Range: (0, 0.25] m/s.
    travel_speed: 0.1
    # Safe height above the highest face of the map. Range: [0.002, 0.1] m.
    clearance: 0.005
    # Impedance stiffness along the approach direction. Range: [10, 3000] N/m.
    normal_stiffness: 1500.0
    # Impedance stiffness across the approach direction. Range: [10, 5000] N/m.
    lateral_stiffness: 2000.0
    # Age after which the wrench or pose counts as stale: the arm holds (then sensor_grace). Range: (0.001, 1] s.
    wrench_timeout: 0.05
    # Age after which the TCP pose (the joint states) counts as stale: the arm holds. Range: (0.001, 1] s.
    pose_timeout: 0.1
    # How long a stale or invalid input, or a retract the arm does not follow, may last before the goal ends SENSOR_FAULT; the arm holds, then the touch resumes from a safe state. 0: at once. Range: [0, 5] s.
    sensor_grace: 0.5
    # Sensor pauses a goal may ride through before it ends SENSOR_FAULT. Range: integer 0..=1000.
    max_sensor_pauses: 10
    # Lower corner of the allowed TCP box, robot base frame [x, y, z]. Range: 3 reals within ±1.5 m.
    workspace_min: [0.2, -0.6, 0.0]
    # Upper corner of the allowed TCP box, robot base frame [x, y, z]; above workspace_min. Range: 3 reals within ±1.5 m.
    workspace_max: [0.8, 0.6, 0.8]
    # Spiral radial increment per step δr, Eq. 11. Range: (0, 0.001] m.
    delta_r: 0.00003
    # Spiral turns per step γ, Eq. 11. Range: (0, 0.5) turns per step.
    gamma: 0.01
    # Registration update spacing along the spiral δ_min, Eq. 12. Range: (0, 0.01] m.
    delta_min: 0.0005
    # Speed of the probe in the plane while sliding in contact (spiral, combined). Range: (0, 0.05] m/s.
    slide_speed: 0.01
    # A force across the normal above this while sliding is a wall met sideways: the probe lifts and touches down at the spiral's next point. Below max_force. Range: (0, 100] N.
    slide_lateral_limit: 5.0
    # A sliding goal ends NOT_FOUND once this much path was slid in contact. Range: (0, 100] m.
    max_slide_path: 1.0
    # Once a touch finds the goal region, keep touching until the hole's centre is located to this, then report it as the hole frame and hole_pose (paper, informed; read when a goal starts). spiral and combined, when > 0, feel the hole's walls from its floor after the drop and report the midpoint between them. 0 = stop at that touch (or drop), whose point is then the hole: anywhere in the goal region, up to its radius from the centre. Range: [0, 0.01] m.
    hole_tolerance: 0.0
    # With a goal's yaw_uncertainty: once a touch finds the goal region, keep touching until the object's yaw is known to ± this (map_yaw_spread; informed, robust; read when a goal starts). 0 = stop at that touch: map_yaw is then what the search's touches told. Range: [0, 0.5] rad.
    yaw_tolerance: 0.0
    # Directory of the bundled maps, resolved against the working directory. Range: a path.
    maps_dir: maps
    # Directories a goal's `map` path may name a file in (symlinks resolved), besides maps_dir. Range: a list of one or more paths.
    map_dirs: [maps]
    # Directory for one MCAP bag per goal; "" = no recording. Range: a path, "" = off.
    record_dir: ''
    # Sign applied to the measured wrench: -1.0 (the default) for franka's external wrench, the force the robot applies to the environment; 1.0 for a sensor that reports the force on the end effector. Range: 1.0 or -1.0.
    force_sign: -1.0
    # Input: external wrench at the end effector, base frame (geometry_msgs/WrenchStamped), signed as force_sign says. Range: a ROS name.
    wrench_topic: /franka_robot_state_broadcaster/external_wrench_in_base_frame
    # Input: joint states (sensor_msgs/JointState). Range: a ROS name.
    joint_states_topic: /joint_states
    # Where the TCP pose comes from, read at start-up: joint_states (forward kinematics of the URDF) or current_pose (geometry_msgs/PoseStamped of the TCP in the base frame, as franka_robot_state_broadcaster publishes O_T_EE: the URDF's TCP only when Desk's end effector is the Franka Hand; the probe offset is added to it). Range: one of joint_states, current_pose.
    pose_source: joint_states
    # Input when pose_source is current_pose (geometry_msgs/PoseStamped). Range: a ROS name.
    current_pose_topic: /franka_robot_state_broadcaster/current_pose
    # Output: equilibrium pose of the impedance controller (geometry_msgs/PoseStamped). Range: a ROS name.
    equilibrium_pose_topic: /cartesian_impedance_example_controller/equilibrium_pose
    # Output: pose with stiffness (touch_locator_msgs/ImpedanceSetpoint). Range: a ROS name.
    setpoint_topic: ~/impedance_setpoint
    # Output: one touch_locator_msgs/Touch per completed touch. Range: a ROS name.
    touches_topic: ~/touches
    # franka_msgs/srv/SetCartesianStiffness service of the franka_example profile; "" = the controller's own (`<controller_name>/set_cartesian_stiffness`). Range: a ROS name, "" = off.
    stiffness_service: ''
    # The Cartesian impedance controller driven, read at start-up: generic (the pose on equilibrium_pose_topic, stiffness in every impedance setpoint), franka_example, crisp or fzi_compliance (their own topics, frame rules and stiffness calls). Range: one of generic, franka_example, crisp, fzi_compliance.
    controller: generic
    # The controller's fully qualified node name; "" = the profile's usual one. Range: a ROS name, "" = off.
    controller_name: ''
    # tf2 frame of the located object on /tf_static (the map frame where the registration places it), child of the robot base frame; ~/search_region is drawn in it. Range: a tf2 frame id (a relative ROS name, no leading /).
    object_frame: touch_locator/object
    # tf2 frame of the located hole on /tf_static (the hole point with the map's orientation), child of the robot base frame, broadcast when a goal succeeds. Range: a tf2 frame id (a relative ROS name, no leading /).
    hole_frame: touch_locator/hole
