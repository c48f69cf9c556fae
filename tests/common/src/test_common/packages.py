"""Files of the workspace's packages, found the way ROS finds them (rospkg over ROS_PACKAGE_PATH), not by counting
parent folders from a test file."""
import pathlib

import rospkg
import yaml

_PACK = rospkg.RosPack()


def package_dir(package):
    """The source folder of catkin package ``package`` (a pathlib.Path)."""
    return pathlib.Path(_PACK.get_path(package))


def package_file(package, *parts):
    """A file inside ``package``'s folder, e.g. ``package_file("node_c_manipulation", "config", "x.yaml")``."""
    return package_dir(package).joinpath(*parts)


def package_yaml(package, *parts):
    """The parsed YAML file ``parts`` of ``package``."""
    return yaml.safe_load(package_file(package, *parts).read_text())


def workspace_root():
    """The workspace's root folder (the one holding src/, sim/ and tests/): tests/common is two levels below it."""
    return package_dir("test_common").resolve().parents[1]


def workspace_src():
    """The catkin source space: every package folder (or link to one) of the workspace is in it."""
    return workspace_root() / "src"
