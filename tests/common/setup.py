# Lets catkin put tests/common/src/test_common on the Python path of the unit tests and the rostest scripts
# (catkin_python_setup); not for pip.
from setuptools import setup
from catkin_pkg.python_setup import generate_distutils_setup

setup(**generate_distutils_setup(packages=["test_common"], package_dir={"": "src"}))
