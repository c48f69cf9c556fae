# The package.xml key that provides each top-level Python module the workspace's packages import, read by
# test_package_dependencies.py. The workspace's own catkin packages (src/*/package.xml) need no entry: a module of
# that name is that package. A module in none of these lists fails the test, naming it: add it here.

# Modules that are the ROS package of the same name (message packages too: `geometry_msgs.msg`).
ros_packages:
  - actionlib
  - actionlib_msgs
  - cv_bridge
  - diagnostic_msgs
  - genpy
  - geometry_msgs
  - message_filters
  - move_base_msgs
  - nav_msgs
  - rosbag
  - rosgraph
  - rosgraph_msgs
  - roslaunch
  - roslib
  - rosmsg
  - rosnode
  - rosparam
  - rospy
  - rosservice
  - rostest
  - rostopic
  - sensor_msgs
  - shape_msgs
  - std_msgs
  - std_srvs
  - tf
  - tf2_geometry_msgs
  - tf2_msgs
  - tf2_ros
  - trajectory_msgs
  - visualization_msgs

# Modules that are not ROS packages: the rosdep key (rosdistro's rosdep/python.yaml) that installs them.
rosdep_keys:
  matplotlib: python3-matplotlib
  numpy: python3-numpy
  PIL: python3-pil
  PyKDL: python3-pykdl
  pytest: python3-pytest
  rospkg: python3-rospkg
  scipy: python3-scipy
  shapely: python3-shapely
  yaml: python3-yaml
  # the venv holds PyPI's opencv-python-headless (requirements.txt); Debian's python3-opencv is the same module
  cv2: python3-opencv
  # PyPI only: rosdep installs it with pip
  pybullet: python3-pybullet-pip
  # OMPL's Python bindings are on PyPI only (the wheel of requirements.txt). rosdistro has no key for them: its
  # `ompl` is the C++ library without bindings. Named after the -pip keys of python.yaml.
  ompl: python3-ompl-pip
  # The AprilTag C library's own binding, Debian's python3-apriltag (catkin_ws_setup.sh installs it with apt), not
  # the PyPI project of that name (another API). rosdistro has no key for it; named as Debian names the package.
  apriltag: python3-apriltag

# Plain Python packages of this workspace outside src/ (not catkin packages, so no key can name them): the folder
# that holds each. catkin_ws_setup.sh installs them into the venv (`pip install -e sim/`). A package that imports
# one must declare the keys of what the imported modules import in turn, found the same way.
workspace_python:
  tiago_sim: sim
