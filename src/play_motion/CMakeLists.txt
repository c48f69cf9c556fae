cmake_minimum_required(VERSION 3.0.2)
project(play_motion)
find_package(catkin REQUIRED COMPONENTS ros_support)
catkin_python_setup()
catkin_package()

ros_support_install()
