cmake_minimum_required(VERSION 3.0.2)
project(test_common)
find_package(catkin REQUIRED)
catkin_python_setup()
catkin_package()
# Nothing is installed: the tests run from the source tree.
