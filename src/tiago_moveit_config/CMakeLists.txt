cmake_minimum_required(VERSION 3.0.2)
project(tiago_moveit_config)
find_package(catkin REQUIRED COMPONENTS ros_support)
catkin_package()

ros_support_install()
