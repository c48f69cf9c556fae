#!/usr/bin/env bash
# One-command, idempotent setup of this catkin workspace on Debian 12 (run as root, or with sudo available).
#   1. apt: ROS 1 (Debian's packages), AprilTag, PyKDL, Xvfb/rviz        (skipped when all are installed)
#   2. .venv from /usr/bin/python3 --system-site-packages                 (skipped when it exists)
#   3. pinned PyPI wheels (requirements.txt) + `pip install -e sim/`      (skipped when the pins are unchanged)
#   4. catkin_make -DPYTHON_EXECUTABLE=/usr/bin/python3                   (incremental)
# A second run does only what changed and takes seconds. Each step prints what it does; a failing step
# stops the script with its name.
set -euo pipefail
cd "$(dirname "$(readlink -f "$0")")"
WS=$(pwd)
# One setup at a time per workspace (parallel catkin_make runs would corrupt build/).
exec 9>"$WS/.setup.lock"; flock 9
export PATH=/usr/bin:/bin:/usr/sbin:/sbin:$PATH
export DEBIAN_FRONTEND=noninteractive
step() { echo "[setup] $*"; }
trap 'echo "[setup] FAILED at step: ${CURRENT_STEP:-?} (line $LINENO)" >&2' ERR

APT_PACKAGES=(
  catkin ros-message-generation ros-message-runtime ros-core-dev rosbash
  python3-rospy python3-roslaunch python3-rostest python3-rostopic python3-rosservice python3-rosnode
  python3-rosbag python3-rosmsg python3-rosparam python3-rosgraph python3-rosmaster
  ros-robot-state-publisher
  python3-actionlib python3-actionlib-msgs libactionlib-msgs-dev libactionlib-dev
  python3-tf2-ros python3-tf2-geometry-msgs python3-tf python3-tf2-msgs libtf2-msgs-dev
  libstd-msgs-dev libgeometry-msgs-dev libsensor-msgs-dev libnav-msgs-dev libtrajectory-msgs-dev
  libvisualization-msgs-dev libmove-base-msgs-dev ros-shape-msgs libshape-msgs-dev python3-shape-msgs ros-rosgraph-msgs libros-rosgraph-msgs-dev
  python3-std-msgs python3-geometry-msgs python3-sensor-msgs python3-nav-msgs python3-trajectory-msgs
  python3-visualization-msgs python3-move-base-msgs python3-rosgraph-msgs ros-std-srvs
  python3-cv-bridge python3-apriltag python3-pykdl python3-numpy python3-yaml python3-shapely python3-venv python3-dev
  rviz xvfb x11-apps imagemagick build-essential cmake git
)

CURRENT_STEP="apt packages"
missing=()
for p in "${APT_PACKAGES[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -gt 0 ]; then
  SUDO=""; [ "$(id -u)" -ne 0 ] && SUDO=sudo
  step "apt-get update; installing ${#missing[@]} packages: ${missing[*]}"
  $SUDO apt-get update -qq
  $SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}" >/tmp/catkin_ws_setup_apt.log 2>&1 \
    || { tail -n 30 /tmp/catkin_ws_setup_apt.log >&2; false; }
else
  step "apt: all ${#APT_PACKAGES[@]} packages already installed"
fi

CURRENT_STEP="venv"
if [ ! -x .venv/bin/python ]; then
  step "creating .venv (/usr/bin/python3 -m venv --system-site-packages)"
  /usr/bin/python3 -m venv --system-site-packages .venv
else
  step ".venv exists"
fi

CURRENT_STEP="pip install"
stamp=.venv/.requirements.sha
want=$(cat requirements.txt constraints.txt sim/pyproject.toml | sha256sum | cut -d' ' -f1)
if [ "$(cat "$stamp" 2>/dev/null)" != "$want" ]; then
  step "pip: installing pinned requirements and sim/ (editable)"
  .venv/bin/python -m pip install -q --disable-pip-version-check -c constraints.txt -r requirements.txt
  .venv/bin/python -m pip install -q --disable-pip-version-check --no-deps --no-build-isolation -e sim/
  echo "$want" > "$stamp"
else
  step "pip: requirements unchanged"
fi

CURRENT_STEP="catkin_make"
step "catkin_make (incremental)"
catkin_make -DPYTHON_EXECUTABLE=/usr/bin/python3 -DCATKIN_ENABLE_TESTING=OFF >/tmp/catkin_ws_setup_make.log 2>&1 \
  || { tail -n 40 /tmp/catkin_ws_setup_make.log >&2; false; }
step "done. Use:  source $WS/.venv/bin/activate && source $WS/devel/setup.bash"
