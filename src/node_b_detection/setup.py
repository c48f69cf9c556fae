# Lets catkin put src/node_b_detection on the Python path (catkin_python_setup); not for pip.
from setuptools import setup
from catkin_pkg.python_setup import generate_distutils_setup

setup(**generate_distutils_setup(packages=["node_b_detection"], package_dir={"": "src"}))
