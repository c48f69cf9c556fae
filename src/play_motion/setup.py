# Lets catkin put src/play_motion on the Python path (catkin_python_setup); not for pip.
from setuptools import setup
from catkin_pkg.python_setup import generate_distutils_setup

setup(**generate_distutils_setup(packages=["play_motion"], package_dir={"": "src"}))
