# Joint limits for planning, loaded into /robot_description_planning (MoveIt's layout). Positions come from the
# URDF. Velocity: MoveIt's override for TIAGo (rad/s, m/s); a value above the URDF's limit is capped at the URDF's,
# which the controllers enforce. Acceleration (rad/s^2, m/s^2): not given by PAL; moderate values that the
# simulation's position controllers track.

# Defaults of the commander's velocity and acceleration scaling factors, in (0, 1].
default_velocity_scaling_factor: 1.0
default_acceleration_scaling_factor: 1.0

joint_limits:
  torso_lift_joint:
    has_velocity_limits: true
    max_velocity: 0.07
    has_acceleration_limits: true
    max_acceleration: 0.2
  arm_1_joint:
    has_velocity_limits: true
    max_velocity: 2.7
    has_acceleration_limits: true
    max_acceleration: 3.0
  arm_2_joint:
    has_velocity_limits: true
    max_velocity: 3.66
    has_acceleration_limits: true
    max_acceleration: 3.0
  arm_3_joint:
    has_velocity_limits: true
    max_velocity: 4.58
    has_acceleration_limits: true
    max_acceleration: 3.0
  arm_4_joint:
    has_velocity_limits: true
    max_velocity: 4.58
    has_acceleration_limits: true
    max_acceleration: 3.0
  arm_5_joint:
    has_velocity_limits: true
    max_velocity: 1.95
    has_acceleration_limits: true
    max_acceleration: 3.0
  arm_6_joint:
    has_velocity_limits: true
    max_velocity: 1.76
    has_acceleration_limits: true
    max_acceleration: 3.0
  arm_7_joint:
    has_velocity_limits: true
    max_velocity: 1.76
    has_acceleration_limits: true
    max_acceleration: 3.0
  gripper_left_finger_joint:
    has_velocity_limits: true
    max_velocity: 0.05
    has_acceleration_limits: true
    max_acceleration: 0.5
  gripper_right_finger_joint:
    has_velocity_limits: true
    max_velocity: 0.05
    has_acceleration_limits: true
    max_acceleration: 0.5
