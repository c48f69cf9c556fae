# Lets catkin put src/apriltag_ros on the Python path (catkin_python_setup); not for pip.
from setuptools import setup
from catkin_pkg.python_setup import generate_distutils_setup

setup(**generate_distutils_setup(packages=["apriltag_ros"], package_dir={"": "src"}))
