cmake_minimum_required(VERSION 3.0.2)
project(moveit_lite)
find_package(catkin REQUIRED COMPONENTS message_generation std_msgs geometry_msgs sensor_msgs trajectory_msgs
  visualization_msgs actionlib_msgs)
catkin_python_setup()
add_message_files(FILES MoveItErrorCodes.msg RobotState.msg RobotTrajectory.msg DisplayTrajectory.msg
  CollisionObject.msg AttachedCollisionObject.msg MotionPlanRequest.msg)
add_service_files(FILES GetMotionPlan.srv GetCartesianPath.srv GetPositionIK.srv ApplyPlanningScene.srv
  GetPlanningScene.srv)
add_action_files(FILES ExecuteTrajectory.action)
generate_messages(DEPENDENCIES std_msgs geometry_msgs sensor_msgs trajectory_msgs actionlib_msgs)
catkin_package(CATKIN_DEPENDS message_runtime std_msgs geometry_msgs sensor_msgs trajectory_msgs actionlib_msgs)
