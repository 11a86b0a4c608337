# A Cartesian impedance target: where the controller's spring pulls the TCP and how stiff
# it is, for controllers that take the stiffness together with the pose.

# Stamp of the command; frame_id is the robot base frame.
std_msgs/Header header
# Equilibrium pose of the TCP in the header's frame (metres, unit quaternion).
geometry_msgs/Pose pose
# Diagonal stiffness: translational x, y, z in N/m, then rotational x, y, z in N·m/rad.
float64[6] stiffness
# Damping ratio per axis, same order (1.0 = critically damped).
float64[6] damping_ratio
