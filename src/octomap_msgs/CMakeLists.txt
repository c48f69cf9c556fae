cmake_minimum_required(VERSION 3.0.2)
project(octomap_msgs)

# Interface-only package: the OctoMap message and service types, no C++ helpers.
set(MSG_DEPS std_msgs geometry_msgs)

find_package(catkin REQUIRED COMPONENTS message_generation ${MSG_DEPS})

add_message_files(FILES
  Octomap.msg
  OctomapWithPose.msg
)

add_service_files(FILES
  GetOctomap.srv
  BoundingBoxQuery.srv
)

generate_messages(DEPENDENCIES ${MSG_DEPS})

catkin_package(CATKIN_DEPENDS message_runtime ${MSG_DEPS})
