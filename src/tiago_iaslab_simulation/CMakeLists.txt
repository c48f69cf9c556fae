cmake_minimum_required(VERSION 3.0.2)
project(tiago_iaslab_simulation)
find_package(catkin REQUIRED COMPONENTS message_generation std_msgs ros_support)
catkin_python_setup()
add_service_files(FILES Objs.srv)
generate_messages(DEPENDENCIES std_msgs)
catkin_package(CATKIN_DEPENDS message_runtime std_msgs)

ros_support_install()
