# IK solvers per planning group, loaded into /move_group (MoveIt's layout). moveit_lite solves with KDL's
# Levenberg-Marquardt solver from random restarts until the timeout, whatever solver is named here; it uses one
# timeout for every group. Its acceptance tolerances are kinematics/* in moveit_lite.yaml.
arm:
  kinematics_solver: kdl_kinematics_plugin/KDLKinematicsPlugin
  kinematics_solver_search_resolution: 0.005   # rad (MoveIt's; not used by moveit_lite)
  kinematics_solver_timeout: 0.05              # s (wall): a query stops this long after a solution
  kinematics_solver_attempts: 3                # MoveIt's; moveit_lite restarts until the timeout instead
arm_torso:
  kinematics_solver: kdl_kinematics_plugin/KDLKinematicsPlugin
  kinematics_solver_search_resolution: 0.005   # rad (MoveIt's; not used by moveit_lite)
  kinematics_solver_timeout: 0.05              # s (wall): a query stops this long after a solution
  kinematics_solver_attempts: 3                # MoveIt's; moveit_lite restarts until the timeout instead
