# Lets catkin put src/mission_report on the Python path (catkin_python_setup); not for pip.
from setuptools import setup
from catkin_pkg.python_setup import generate_distutils_setup

setup(**generate_distutils_setup(packages=["mission_report"], package_dir={"": "src"}))
