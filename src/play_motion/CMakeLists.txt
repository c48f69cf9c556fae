cmake_minimum_required(VERSION 3.0.2)
project(play_motion)
find_package(catkin REQUIRED)
catkin_python_setup()
catkin_package()

# Install space (catkin_make install). Scripts go to lib/<package>/, where rosrun and roslaunch look, and keep their
# `#!/usr/bin/env python3`: the python3 on PATH (the venv's, with the pinned PyPI wheels) runs them there, as it runs
# scripts/ in the devel space. The DESTINATION is absolute so that catkin_install_python writes no devel-space
# relay: rosrun and roslaunch would take the relay before scripts/, and it runs under PYTHON_EXECUTABLE, the system
# python3 that lacks the venv's wheels.
file(GLOB _scripts LIST_DIRECTORIES false CONFIGURE_DEPENDS "${PROJECT_SOURCE_DIR}/scripts/*")
if(_scripts)
  catkin_install_python(PROGRAMS ${_scripts} DESTINATION "${CMAKE_INSTALL_PREFIX}/${CATKIN_PACKAGE_BIN_DESTINATION}")
endif()
# The data that launch files and nodes find with $(find <package>) or rospkg: share/<package>/<folder>.
foreach(_dir launch config rviz urdf meshes worlds maps)
  if(IS_DIRECTORY "${PROJECT_SOURCE_DIR}/${_dir}")
    install(DIRECTORY ${_dir} DESTINATION ${CATKIN_PACKAGE_SHARE_DESTINATION})
  endif()
endforeach()

# Install space (catkin_make install). Scripts go to lib/<package>/, where rosrun and roslaunch look, and keep their
# `#!/usr/bin/env python3`: the python3 on PATH (the venv's) runs them there, as it runs scripts/ in the devel space.
# The DESTINATION is absolute so that catkin_install_python writes no devel-space relay (rosrun would take it before
# scripts/, and it runs under PYTHON_EXECUTABLE, the system python3 without the venv's wheels).
file(GLOB _scripts LIST_DIRECTORIES false CONFIGURE_DEPENDS "${PROJECT_SOURCE_DIR}/scripts/*")
if(_scripts)
  catkin_install_python(PROGRAMS ${_scripts} DESTINATION "${CMAKE_INSTALL_PREFIX}/${CATKIN_PACKAGE_BIN_DESTINATION}")
endif()
# The data that launch files find with $(find play_motion): share/play_motion/<folder>.
install(DIRECTORY launch config DESTINATION ${CATKIN_PACKAGE_SHARE_DESTINATION})
