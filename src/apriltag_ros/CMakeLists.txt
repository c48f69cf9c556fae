cmake_minimum_required(VERSION 3.0.2)
project(apriltag_ros)
find_package(catkin REQUIRED COMPONENTS message_generation std_msgs geometry_msgs sensor_msgs ros_support)
catkin_python_setup()
add_message_files(FILES AprilTagDetection.msg AprilTagDetectionArray.msg)
generate_messages(DEPENDENCIES std_msgs geometry_msgs sensor_msgs)
catkin_package(CATKIN_DEPENDS message_runtime std_msgs geometry_msgs sensor_msgs)

ros_support_install()
