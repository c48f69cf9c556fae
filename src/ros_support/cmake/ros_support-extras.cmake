# ros_support_install(): the install rules every package of the workspace shares, called after catkin_package().
#
# Scripts (scripts/*, found again at each build) go to lib/<package>/, where rosrun and roslaunch look, and keep
# their `#!/usr/bin/env python3`: the python3 on PATH (the venv's, with the pinned PyPI wheels) runs them there as it
# runs scripts/ in the devel space. The DESTINATION is absolute so that catkin_install_python writes no devel-space
# relay: rosrun and roslaunch would take the relay before scripts/, and it runs under PYTHON_EXECUTABLE, the system
# python3 that lacks the venv's wheels.
# The data that launch files and nodes find with $(find <package>) or rospkg go to share/<package>/<folder>, for
# each of the folders that exists.
macro(ros_support_install)
  file(GLOB _ros_support_scripts LIST_DIRECTORIES false CONFIGURE_DEPENDS "${PROJECT_SOURCE_DIR}/scripts/*")
  if(_ros_support_scripts)
    catkin_install_python(PROGRAMS ${_ros_support_scripts}
                          DESTINATION "${CMAKE_INSTALL_PREFIX}/${CATKIN_PACKAGE_BIN_DESTINATION}")
  endif()
  foreach(_ros_support_dir launch config rviz urdf meshes worlds maps)
    if(IS_DIRECTORY "${PROJECT_SOURCE_DIR}/${_ros_support_dir}")
      install(DIRECTORY ${_ros_support_dir} DESTINATION ${CATKIN_PACKAGE_SHARE_DESTINATION})
    endif()
  endforeach()
endmacro()
