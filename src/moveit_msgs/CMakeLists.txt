cmake_minimum_required(VERSION 3.0.2)
project(moveit_msgs)

# Interface-only package: message, service and action definitions, no code.
set(MSG_DEPS std_msgs geometry_msgs sensor_msgs trajectory_msgs shape_msgs
  actionlib_msgs object_recognition_msgs octomap_msgs)

find_package(catkin REQUIRED COMPONENTS message_generation ${MSG_DEPS})

add_message_files(FILES
  AllowedCollisionEntry.msg
  AllowedCollisionMatrix.msg
  AttachedCollisionObject.msg
  BoundingVolume.msg
  CartesianPoint.msg
  CartesianTrajectory.msg
  CartesianTrajectoryPoint.msg
  CollisionObject.msg
  ConstraintEvalResult.msg
  Constraints.msg
  ContactInformation.msg
  CostSource.msg
  DisplayRobotState.msg
  DisplayTrajectory.msg
  GenericTrajectory.msg
  Grasp.msg
  GripperTranslation.msg
  JointConstraint.msg
  JointLimits.msg
  KinematicSolverInfo.msg
  LinkPadding.msg
  LinkScale.msg
  MotionPlanDetailedResponse.msg
  MotionPlanRequest.msg
  MotionPlanResponse.msg
  MotionSequenceItem.msg
  MotionSequenceRequest.msg
  MotionSequenceResponse.msg
  MoveItErrorCodes.msg
  ObjectColor.msg
  OrientationConstraint.msg
  OrientedBoundingBox.msg
  PlaceLocation.msg
  PlannerInterfaceDescription.msg
  PlannerParams.msg
  PlanningOptions.msg
  PlanningScene.msg
  PlanningSceneComponents.msg
  PlanningSceneWorld.msg
  PositionConstraint.msg
  PositionIKRequest.msg
  RobotState.msg
  RobotTrajectory.msg
  TrajectoryConstraints.msg
  VisibilityConstraint.msg
  WorkspaceParameters.msg
)

add_service_files(FILES
  ApplyPlanningScene.srv
  ChangeControlDimensions.srv
  ChangeDriftDimensions.srv
  CheckIfRobotStateExistsInWarehouse.srv
  DeleteRobotStateFromWarehouse.srv
  ExecuteKnownTrajectory.srv
  GetCartesianPath.srv
  GetMotionPlan.srv
  GetMotionSequence.srv
  GetPlannerParams.srv
  GetPlanningScene.srv
  GetPositionFK.srv
  GetPositionIK.srv
  GetRobotStateFromWarehouse.srv
  GetStateValidity.srv
  GraspPlanning.srv
  ListRobotStatesInWarehouse.srv
  LoadMap.srv
  QueryPlannerInterfaces.srv
  RenameRobotStateInWarehouse.srv
  SaveMap.srv
  SaveRobotStateToWarehouse.srv
  SetPlannerParams.srv
  UpdatePointcloudOctomap.srv
)

add_action_files(FILES
  ExecuteTrajectory.action
  MoveGroup.action
  MoveGroupSequence.action
  Pickup.action
  Place.action
)

generate_messages(DEPENDENCIES ${MSG_DEPS})

catkin_package(CATKIN_DEPENDS message_runtime ${MSG_DEPS})
