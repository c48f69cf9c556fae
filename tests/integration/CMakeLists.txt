cmake_minimum_required(VERSION 3.0.2)
project(integration_tests)
find_package(catkin REQUIRED)
catkin_package()
# Nothing is installed: rostest runs these tests and their scripts from the source tree.
