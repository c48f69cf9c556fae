# Lets catkin put src/node_a_mission on the Python path (catkin_python_setup); not for pip.
from setuptools import setup
from catkin_pkg.python_setup import generate_distutils_setup

setup(**generate_distutils_setup(packages=["node_a_mission", "node_a_mission.adapters"], package_dir={"": "src"}))
