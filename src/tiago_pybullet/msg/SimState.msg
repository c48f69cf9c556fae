# One tick of the simulated robot's state, as sim_node's loop writes it once to state_relay, which publishes it on the
# topics the TIAGo drivers use: /clock (when clock_due; the clock reads joint_state's stamp), /joint_states,
# /mobile_base_controller/odom, and on /tf the transform odometry.header.frame_id -> odometry.child_frame_id at
# odometry's pose. All stamps are the same sim time.
bool clock_due
sensor_msgs/JointState joint_state
nav_msgs/Odometry odometry
