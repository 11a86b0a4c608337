# Parameters of the touch_locator node, ROS 2 params-file format:
#   touch_locator --ros-args --params-file config/touch_locator.yaml
# The key is the node's fully qualified name; for a node started with __ns:=/robot write
# `/robot/touch_locator:` (or `/**/touch_locator:` for any namespace).
# Every value below is the built-in default; ranges are checked on load and on `ros2 param set`.
touch_locator:
  ros__parameters:
    # registration (Nemec et al. 2025)
    sigma_d: 0.2            # [0, 1] relative spread of ‖d‖ (the paper's "20" is 0.20)
    n_d: 20                 # 1..=200 displacement lengths sampled
    strategy: informed      # paper | informed | probabilistic | random | spiral | combined
    max_touches: 60         # 1..=10000 touch budget of a goal (goal field 0 = this)
    # guarded touch
    force_threshold: 3.0    # (0, 50] N along the normal that counts as contact
    max_force: 15.0         # (force_threshold, 100] N: abort FORCE_LIMIT
    approach_speed: 0.025   # (0, 0.05] m/s descent
    travel_speed: 0.1       # (0, 0.25] m/s free moves
    clearance: 0.005        # [0.002, 0.1] m above the highest face
    normal_stiffness: 1500.0    # [10, 3000] N/m along the approach
    lateral_stiffness: 2000.0   # [10, 5000] N/m across it
    wrench_timeout: 0.05    # (0.001, 1] s: older wrench = SENSOR_FAULT
    workspace_min: [0.2, -0.6, 0.0]   # m, robot base frame, below workspace_max
    workspace_max: [0.8, 0.6, 0.8]
    # spiral search (Eqs. 11-12)
    delta_r: 3.0e-5         # (0, 0.001] m radial step
    gamma: 0.01             # (0, 0.5) turns per step
    delta_min: 5.0e-4       # (0, 0.01] m between registration updates
    # files
    maps_dir: maps          # bundled maps
    record_dir: ""          # one MCAP bag per goal here; "" = off
    # sensor and topics (defaults follow franka_ros2)
    force_sign: 1.0         # -1.0 for sensors reporting the reaction force
    wrench_topic: /franka_robot_state_broadcaster/external_wrench_in_base_frame
    joint_states_topic: /joint_states
    equilibrium_pose_topic: /cartesian_impedance_example_controller/equilibrium_pose
    setpoint_topic: ~/impedance_setpoint
    touches_topic: ~/touches
    stiffness_service: ""   # franka_msgs/srv/SetCartesianStiffness service; "" = off
