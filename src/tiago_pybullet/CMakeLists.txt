cmake_minimum_required(VERSION 3.0.2)
project(tiago_pybullet)
find_package(catkin REQUIRED COMPONENTS message_generation roscpp std_msgs geometry_msgs sensor_msgs nav_msgs
                                        rosgraph_msgs tf2_msgs ros_support)
catkin_python_setup()
add_message_files(FILES ModelStates.msg Contact.msg SimState.msg)
add_service_files(FILES SetModelState.srv Reset.srv)
generate_messages(DEPENDENCIES std_msgs geometry_msgs sensor_msgs nav_msgs)
catkin_package(CATKIN_DEPENDS message_runtime std_msgs geometry_msgs sensor_msgs nav_msgs)

# state_relay (C++): fans sim_node's one message per tick out onto /clock, /joint_states, odometry and /tf
include_directories(${catkin_INCLUDE_DIRS})
add_executable(state_relay src/state_relay.cpp)
add_dependencies(state_relay ${PROJECT_NAME}_generate_messages_cpp)
target_link_libraries(state_relay ${catkin_LIBRARIES})
install(TARGETS state_relay RUNTIME DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})

ros_support_install()
