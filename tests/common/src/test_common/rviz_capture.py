"""rviz under Xvfb for the tests: a private X display, screenshots as arrays, and the robot-pixel count.

mission.rviz's view is an orbit view targeted at base_footprint, so the robot is drawn around the centre of the 3D
panel; its light grey shaded links are the only bright neutral pixels there (the map is drawn at alpha 0.3 on a
dark background, the laser in red).
"""
import os
import subprocess

import numpy as np

from test_common.packages import package_file, workspace_root

CONFIG = package_file("node_a_mission", "rviz", "mission.rviz")
ARTIFACTS = workspace_root() / "artifacts"
SCREEN = (1280, 800)
# The 3D panel of mission.rviz starts right of the 345 px left dock; the robot sits around its centre.
ROBOT_REGION = (slice(230, 600), slice(650, 980))  # rows, columns
MIN_ROBOT_PIXELS = 3000
DISPLAYS_REGION = (slice(480, 740), slice(5, 340))  # the Displays list of the left dock


def start_xvfb():
    """(Xvfb process, display name such as ':3'): Xvfb picks a free display and tells it through -displayfd."""
    read_fd, write_fd = os.pipe()
    proc = subprocess.Popen(["Xvfb", "-displayfd", str(write_fd), "-screen", "0", "%dx%dx24" % SCREEN,
                             "-nolisten", "tcp"], pass_fds=(write_fd,), stderr=subprocess.DEVNULL)
    os.close(write_fd)
    with os.fdopen(read_fd) as f:
        return proc, ":" + f.readline().strip()


def screenshot(display, path):
    """The whole screen of ``display`` saved as PNG at ``path`` and returned as an H x W x 3 uint8 array."""
    xwd = subprocess.run(["xwd", "-root", "-silent", "-display", display], stdout=subprocess.PIPE, check=True).stdout
    subprocess.run(["convert", "xwd:-", str(path)], input=xwd, check=True)
    raw = subprocess.run(["convert", str(path), "-depth", "8", "rgb:-"], stdout=subprocess.PIPE, check=True).stdout
    return np.frombuffer(raw, np.uint8).reshape(SCREEN[1], SCREEN[0], 3)


def main_window_up(img):
    """Whether rviz's main window is drawn: the Displays list in the left dock is a light Qt panel. (rviz's splash
    screen, black around a picture of white letters and a robot, would otherwise pass for the robot.)"""
    return float(img[DISPLAYS_REGION].mean()) > 170.0


def robot_pixels(img):
    """How many bright neutral (robot-coloured) pixels the robot's region of the 3D panel holds (0 while the main
    window is not up)."""
    if not main_window_up(img):
        return 0
    region = img[ROBOT_REGION].astype(int)
    bright = region.min(axis=2) > 150
    neutral = region.max(axis=2) - region.min(axis=2) < 30
    return int((bright & neutral).sum())


def stop(*procs):
    """Terminate, then kill what does not end within 10 s."""
    for proc in procs:
        if proc is None or proc.poll() is not None:
            continue
        proc.terminate()
        try:
            proc.wait(10)
        except subprocess.TimeoutExpired:
            proc.kill()
