#!/usr/bin/env bash
# Runs the mission headless, as fast as the machine allows, after setting up what it needs.
# Arguments are mission.launch arguments (seed:=N place_mode:=fixed|laser rtf:=R gui:=true report:=PATH ...).
# Exit 0 when every object is placed; non-zero with a one-line reason otherwise.
set -euo pipefail
cd "$(dirname "$(readlink -f "$0")")"
bash catkin_ws_setup.sh >&2
# ROS's setup files read unset variables: source them with -u off.
set +u
# shellcheck disable=SC1091
source .venv/bin/activate
# shellcheck disable=SC1091
source devel/setup.bash
set -u
if [ -x src/node_a_mission/scripts/run_mission ]; then
  exec rosrun node_a_mission run_mission "$@"
fi
echo "The mission launcher (node_a_mission) is not built yet. The workspace provides:"
rospack list | grep "$(pwd)/src" | awk '{print "  package", $1}'
for p in apriltag_ros control_msgs gazebo_ros_link_attacher pick_place_msgs tiago_iaslab_simulation; do
  rosmsg package "$p" 2>/dev/null | sed 's/^/  msg /'
  rossrv package "$p" 2>/dev/null | sed 's/^/  srv /'
done
exit 1
