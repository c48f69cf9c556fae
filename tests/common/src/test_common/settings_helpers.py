"""Helpers of the settings tests: a package's YAML as ``rosparam load`` puts it on the parameter server, what a
launch file loads into a node's namespace (``roslaunch --dump-params``: no master needed), and one-key changes."""
import copy
import subprocess

import yaml

from test_common.packages import package_yaml  # noqa: F401  (the settings tests' entry point)

DELETE = object()


def launch_namespace(package, launch_file, node, *args):
    """The parameters a launch file (``package``'s ``launch_file``, or the path ``package`` when ``launch_file`` is
    None) with launch ``args`` gives ``/node``: a nested dict, as rospy.get_param("~") returns it there."""
    where = [package] if launch_file is None else [package, launch_file]
    res = subprocess.run(["roslaunch", "--dump-params"] + where + list(args), stdout=subprocess.PIPE,
                         stderr=subprocess.PIPE, text=True, timeout=60)
    params = yaml.safe_load(res.stdout)
    if res.returncode != 0 or not isinstance(params, dict):     # roslaunch exits 0 on a file it cannot load
        raise AssertionError("roslaunch --dump-params %s: %s" % (" ".join(where), res.stderr.strip()))
    prefix = "/%s/" % node
    tree = {}
    for name, value in params.items():
        if not name.startswith(prefix):
            continue
        *parents, key = name[len(prefix):].split("/")
        node_dict = tree
        for p in parents:
            node_dict = node_dict.setdefault(p, {})
        node_dict[key] = value
    return tree


def changed(data, path, value):
    """A deep copy of ``data`` with the key at ``path`` ("a/b", list indices as numbers) set to ``value`` or, for
    DELETE, removed."""
    data = copy.deepcopy(data)
    *parents, key = path.split("/")
    node = data
    for p in parents:
        node = node[int(p)] if isinstance(node, list) else node[p]
    key = int(key) if isinstance(node, list) else key
    if value is DELETE:
        del node[key]
    else:
        node[key] = value
    return data
