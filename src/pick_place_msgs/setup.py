# Lets catkin put src/pick_place_msgs (the gripper's shared holding test) on the Python path next to the generated
# message modules (catkin_python_setup); not for pip.
from setuptools import setup
from catkin_pkg.python_setup import generate_distutils_setup

setup(**generate_distutils_setup(packages=["pick_place_msgs"], package_dir={"": "src"}))
