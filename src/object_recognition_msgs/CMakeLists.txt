cmake_minimum_required(VERSION 3.0.2)
project(object_recognition_msgs)

# Interface-only package: only ObjectType, the type moveit_msgs/CollisionObject refers to.
set(MSG_DEPS std_msgs)

find_package(catkin REQUIRED COMPONENTS message_generation ${MSG_DEPS})

add_message_files(FILES
  ObjectType.msg
)

generate_messages(DEPENDENCIES ${MSG_DEPS})

catkin_package(CATKIN_DEPENDS message_runtime ${MSG_DEPS})
