"""Every package.xml declares what its package needs: the Python it imports, and for message packages what their
definitions use.

Imports: each catkin package of src/ is walked with ast (src/**/*.py and the Python files of scripts/); each imported
top-level module is mapped to the key that provides it (module_keys.yaml: a ROS package name or a rosdep key; a
workspace package by its name) and that key must be one of the package's run-time dependencies (``<depend>`` or
``<exec_depend>``). The standard library and the package's own modules need no key. A module of a plain Python
package of the workspace (tiago_sim, sim/) has no key of its own: importing it needs the keys of what that module
imports in turn.

Messages: a package with msg/, srv/ or action/ builds with message_generation, runs with message_runtime, and every
package its definitions use (``geometry_msgs/Pose``; ``Header``: std_msgs; an action: actionlib_msgs) is both a build
and a run dependency in package.xml and in CMakeLists.txt's find_package, generate_messages and catkin_package.
"""
import ast
import pathlib
import re
import sys
import xml.etree.ElementTree as ET

import pytest
import yaml

from test_common.packages import workspace_root, workspace_src

ROOT = workspace_root()
SRC = workspace_src()
KEYS = yaml.safe_load(pathlib.Path(__file__).with_name("module_keys.yaml").read_text())
STDLIB = set(sys.stdlib_module_names)
RUN_TAGS = ("depend", "exec_depend", "run_depend")
BUILD_TAGS = ("depend", "build_depend")
PYTHON_SHEBANG = re.compile(r"#!.*\bpython")


def catkin_packages(src=SRC):
    """{package name: folder} of the catkin packages directly under ``src`` (symlinked folders too)."""
    out = {}
    for xml in sorted(src.glob("*/package.xml")):
        out[ET.parse(xml).getroot().findtext("name").strip()] = xml.parent
    return out


def declared(package_xml, tags):
    """The dependency names of ``package_xml`` (its text) under the given tags."""
    root = ET.fromstring(package_xml)
    return {e.text.strip() for tag in tags for e in root.findall(tag) if e.text}


def python_files(pkg_dir):
    """src/**/*.py and the files of scripts/ that are Python (a .py name or a python shebang)."""
    files = sorted((pkg_dir / "src").rglob("*.py")) if (pkg_dir / "src").is_dir() else []
    scripts = pkg_dir / "scripts"
    for f in sorted(scripts.iterdir()) if scripts.is_dir() else ():
        if not f.is_file():
            continue
        with f.open(errors="replace") as fh:
            first = fh.readline()
        if f.suffix == ".py" or PYTHON_SHEBANG.match(first):
            files.append(f)
    return files


def imports(path):
    """(module, line) of each absolute import in a file; ``from m import a`` gives ``m`` and ``m.a`` (which may be a
    submodule)."""
    tree = ast.parse(path.read_text(), str(path))
    for node in ast.walk(tree):
        if isinstance(node, ast.Import):
            for alias in node.names:
                yield alias.name, node.lineno
        elif isinstance(node, ast.ImportFrom) and node.level == 0 and node.module:
            yield node.module, node.lineno
            for alias in node.names:
                if alias.name != "*":
                    yield "%s.%s" % (node.module, alias.name), node.lineno


def own_modules(pkg_dir):
    """Top-level module names the package provides itself: its Python packages and modules under src/, and its
    scripts (a script imports its neighbours in scripts/)."""
    names = set()
    src = pkg_dir / "src"
    for p in src.iterdir() if src.is_dir() else ():
        if p.is_dir() and (p / "__init__.py").exists():
            names.add(p.name)
        elif p.suffix == ".py":
            names.add(p.stem)
    scripts = pkg_dir / "scripts"
    for p in scripts.iterdir() if scripts.is_dir() else ():
        names.add(p.stem if p.suffix == ".py" else p.name)
    return names


class PlainPackage:
    """A plain Python package of the workspace (no package.xml): which third-party modules importing one of its
    modules brings in, following its own imports (absolute and relative) through the package."""

    def __init__(self, name, folder):
        self.name = name
        self.root = folder / name
        self._deps = {}  # module -> (own modules it imports, third-party top-level modules it imports)

    def _file(self, module):
        rel = pathlib.Path(*module.split("."))
        for f in (self.root.parent / rel / "__init__.py", (self.root.parent / rel).with_suffix(".py")):
            if f.is_file():
                return f
        return None

    def _scan(self, module):
        if module not in self._deps:
            own, third = set(), set()
            path = self._file(module)
            tree = ast.parse(path.read_text(), str(path)) if path else ast.Module(body=[], type_ignores=[])
            package = module if path and path.name == "__init__.py" else module.rpartition(".")[0]
            for node in ast.walk(tree):
                if isinstance(node, ast.Import):
                    found = [a.name for a in node.names]
                elif isinstance(node, ast.ImportFrom):
                    base = node.module or ""
                    if node.level:
                        parts = package.split(".")[:len(package.split(".")) - (node.level - 1)]
                        base = ".".join(parts + ([node.module] if node.module else []))
                    found = [base] + ["%s.%s" % (base, a.name) for a in node.names if a.name != "*"]
                else:
                    continue
                for m in filter(None, found):
                    if m.split(".")[0] == self.name:
                        if self._file(m):
                            own.add(m)
                    elif m.split(".")[0] not in STDLIB:
                        third.add(m.split(".")[0])
            self._deps[module] = (own, third)
        return self._deps[module]

    def third_party(self, module):
        """Top-level third-party modules that ``import module`` executes (its parents' __init__ files included)."""
        parts = module.split(".")
        todo = [".".join(parts[:i]) for i in range(1, len(parts) + 1) if self._file(".".join(parts[:i]))]
        seen, out = set(), set()
        while todo:
            m = todo.pop()
            if m in seen:
                continue
            seen.add(m)
            own, third = self._scan(m)
            out |= third
            for o in own:
                op = o.split(".")
                todo += [".".join(op[:i]) for i in range(1, len(op) + 1)]
        return out


PLAIN = {name: PlainPackage(name, ROOT / folder) for name, folder in KEYS["workspace_python"].items()}


def key_of(module, workspace):
    """The key providing top-level ``module``, or None when module_keys.yaml does not know it."""
    if module in workspace or module in KEYS["ros_packages"]:
        return module
    return KEYS["rosdep_keys"].get(module)


def import_problems(name, pkg_dir, package_xml, workspace, plain=PLAIN):
    """One line per missing key: package, module, the file and line importing it and the key to declare."""
    have = declared(package_xml, RUN_TAGS)
    own = own_modules(pkg_dir)
    needed = {}  # key -> first "file:line (module)" needing it
    unknown = {}
    for path in python_files(pkg_dir):
        where = "%s:%%d" % path.relative_to(pkg_dir)
        for module, line in imports(path):
            top = module.split(".")[0]
            if top in STDLIB or top in own:
                continue
            if top in plain:
                for third in sorted(plain[top].third_party(module)):
                    key = key_of(third, workspace)
                    via = "%s via %s" % (third, module)
                    if key is None:
                        unknown.setdefault(via, where % line)
                    else:
                        needed.setdefault(key, (via, where % line))
                continue
            key = key_of(top, workspace)
            if key is None:
                unknown.setdefault(top, where % line)
            else:
                needed.setdefault(key, (top, where % line))
    out = ["%s: imports %s (%s) but package.xml declares no %s" % (name, module, where, key)
           for key, (module, where) in sorted(needed.items()) if key not in have]
    out += ["%s: imports %s (%s), a module with no key in module_keys.yaml" % (name, module, where)
            for module, where in sorted(unknown.items())]
    return out


PACKAGES = catkin_packages()


def test_the_walk_finds_the_packages_and_their_imports():
    assert {"node_a_mission", "tiago_pybullet", "moveit_lite", "pick_place_msgs"} <= set(PACKAGES)
    files = python_files(PACKAGES["tiago_pybullet"])
    assert any(f.name == "sim_node" for f in files) and any(f.suffix == ".py" for f in files)
    assert {"rospy", "tiago_sim"} <= {m.split(".")[0] for f in files for m, _ in imports(f)}
    assert "pybullet" in PLAIN["tiago_sim"].third_party("tiago_sim.simulation")


@pytest.mark.parametrize("name", sorted(PACKAGES))
def test_package_xml_declares_what_the_code_imports(name):
    pkg_dir = PACKAGES[name]
    problems = import_problems(name, pkg_dir, (pkg_dir / "package.xml").read_text(), set(PACKAGES))
    assert not problems, "\n".join(problems)


def test_a_dependency_removed_from_a_real_package_is_reported():
    pkg_dir = PACKAGES["node_a_mission"]
    text = (pkg_dir / "package.xml").read_text()
    assert "<exec_depend>rospy</exec_depend>" in text
    before = import_problems("node_a_mission", pkg_dir, text, set(PACKAGES))
    after = import_problems("node_a_mission", pkg_dir, text.replace("<exec_depend>rospy</exec_depend>", ""),
                            set(PACKAGES))
    added = sorted(set(after) - set(before))
    assert len(added) == 1, added
    assert added[0].startswith("node_a_mission: imports rospy (") and added[0].endswith("declares no rospy")


def _package(tmp_path, depends, script):
    pkg = tmp_path / "demo_pkg"
    (pkg / "src" / "demo_pkg").mkdir(parents=True)
    (pkg / "scripts").mkdir()
    (pkg / "src" / "demo_pkg" / "__init__.py").write_text("import os\nfrom demo_pkg import helper\n")
    (pkg / "src" / "demo_pkg" / "helper.py").write_text("import yaml\nfrom geometry_msgs.msg import Pose\n")
    (pkg / "scripts" / "demo_node").write_text("#!/usr/bin/env python3\n" + script)
    (pkg / "scripts" / "README").write_text("import not_python\n")      # no shebang, no .py: not walked
    (pkg / "scripts" / "neighbour.py").write_text("import rospy\n")
    xml = "<package format=\"2\"><name>demo_pkg</name>%s</package>" % "".join(
        "<%s>%s</%s>" % (tag, key, tag) for tag, key in depends)
    (pkg / "package.xml").write_text(xml)
    return pkg, xml


def test_missing_keys_name_the_package_module_file_and_key(tmp_path):
    pkg, xml = _package(tmp_path, [("exec_depend", "rospy"), ("build_depend", "python3-yaml")],
                        "import neighbour\nimport cv2.aruco\nimport frobnicate\n")
    problems = import_problems("demo_pkg", pkg, xml, {"demo_pkg"})
    assert problems == [
        "demo_pkg: imports geometry_msgs (src/demo_pkg/helper.py:2) but package.xml declares no geometry_msgs",
        "demo_pkg: imports cv2 (scripts/demo_node:3) but package.xml declares no python3-opencv",
        "demo_pkg: imports yaml (src/demo_pkg/helper.py:1) but package.xml declares no python3-yaml",
        "demo_pkg: imports frobnicate (scripts/demo_node:4), a module with no key in module_keys.yaml",
    ]


def test_a_plain_workspace_package_brings_the_keys_of_what_it_imports(tmp_path):
    (tmp_path / "lib" / "plain" / "sub").mkdir(parents=True)
    (tmp_path / "lib" / "plain" / "__init__.py").write_text('"""no imports"""\n')
    (tmp_path / "lib" / "plain" / "model.py").write_text("import math\nimport numpy\nfrom .paths import DATA\n")
    (tmp_path / "lib" / "plain" / "paths.py").write_text("import yaml\n")
    (tmp_path / "lib" / "plain" / "physics.py").write_text("import pybullet\n")
    (tmp_path / "lib" / "plain" / "sub" / "__init__.py").write_text("from .. import model\n")
    plain = {"plain": PlainPackage("plain", tmp_path / "lib")}
    assert plain["plain"].third_party("plain.model") == {"numpy", "yaml"}
    assert plain["plain"].third_party("plain.sub") == {"numpy", "yaml"}
    assert plain["plain"].third_party("plain.physics") == {"pybullet"}
    pkg, xml = _package(tmp_path, [("depend", "python3-numpy"), ("exec_depend", "rospy"),
                                   ("exec_depend", "geometry_msgs"), ("exec_depend", "python3-yaml")],
                        "from plain.physics import step\nfrom plain import model\n")
    assert import_problems("demo_pkg", pkg, xml, {"demo_pkg"}, plain) == [
        "demo_pkg: imports pybullet via plain.physics (scripts/demo_node:2) but package.xml declares no "
        "python3-pybullet-pip"]


# --- message packages ---------------------------------------------------------------------------------------------

def definition_dependencies(pkg_dir):
    """Packages the msg/srv/action files of a package use (its own name excluded)."""
    used = set()
    for kind in ("msg", "srv", "action"):
        for f in sorted((pkg_dir / kind).glob("*." + kind)):
            if kind == "action":
                used.add("actionlib_msgs")      # the generated action messages' GoalID, GoalStatus (and its Header)
            for line in f.read_text().splitlines():
                line = line.split("#", 1)[0].strip()
                if not line or line == "---" or "=" in line:  # separators and constants (built-in types only)
                    continue
                field_type = re.sub(r"\[\d*\]$", "", line.split()[0])
                if field_type == "Header":
                    used.add("std_msgs")
                elif "/" in field_type:
                    used.add(field_type.split("/")[0])
    return used - {pkg_dir.name}


def cmake_calls(text):
    """{command: [argument lists]} of a simple CMakeLists.txt, ``${VAR}`` expanded from its set() calls."""
    text = re.sub(r"#[^\n]*", "", text)
    variables, calls = {}, {}
    for command, body in re.findall(r"(\w+)\s*\(([^)]*)\)", text):
        args = []
        for arg in body.split():
            expanded = re.sub(r"\$\{(\w+)\}", lambda m: " ".join(variables.get(m.group(1), [])), arg)
            args += expanded.split()
        if command.lower() == "set" and args:
            variables[args[0]] = args[1:]
        calls.setdefault(command.lower(), []).append(args)
    return calls


def keyword_args(calls, command, keyword):
    """Arguments after ``keyword`` (up to the next all-caps keyword) over all calls of ``command``."""
    out = set()
    for args in calls.get(command, []):
        if keyword in args:
            for a in args[args.index(keyword) + 1:]:
                if re.fullmatch(r"[A-Z_]+", a):
                    break
                out.add(a)
    return out


MESSAGE_PACKAGES = sorted(n for n, d in PACKAGES.items() if any((d / k).is_dir() for k in ("msg", "srv", "action")))


def test_the_message_packages_are_found():
    assert {"pick_place_msgs", "moveit_msgs", "control_msgs", "tiago_pybullet"} <= set(MESSAGE_PACKAGES)
    assert definition_dependencies(PACKAGES["control_msgs"]) == {"actionlib_msgs", "geometry_msgs", "std_msgs",
                                                                  "trajectory_msgs"}


def message_problems(name, pkg_dir):
    """One line per dependency a message package misses, naming where it is missing."""
    xml = (pkg_dir / "package.xml").read_text()
    build, run = declared(xml, BUILD_TAGS), declared(xml, RUN_TAGS)
    calls = cmake_calls((pkg_dir / "CMakeLists.txt").read_text())
    places = {"package.xml build_depend/depend": build, "package.xml exec_depend/depend": run,
              "find_package COMPONENTS": keyword_args(calls, "find_package", "COMPONENTS"),
              "catkin_package CATKIN_DEPENDS": keyword_args(calls, "catkin_package", "CATKIN_DEPENDS")}
    generated = keyword_args(calls, "generate_messages", "DEPENDENCIES")
    uses = definition_dependencies(pkg_dir)
    tools = [("message_generation", "package.xml build_depend/depend"),
             ("message_generation", "find_package COMPONENTS"),
             ("message_runtime", "package.xml exec_depend/depend"),
             ("message_runtime", "catkin_package CATKIN_DEPENDS")]
    problems = ["%s: no %s in %s" % (name, dep, where) for dep, where in tools if dep not in places[where]]
    for dep in sorted(uses | generated):
        problems += ["%s: uses %s, missing from %s" % (name, dep, where)
                     for where, have in places.items() if dep not in have]
        if dep not in generated:
            problems.append("%s: uses %s, missing from generate_messages DEPENDENCIES" % (name, dep))
    return problems


@pytest.mark.parametrize("name", MESSAGE_PACKAGES)
def test_message_package_depends_on_what_its_definitions_use(name):
    problems = message_problems(name, PACKAGES[name])
    assert not problems, "\n".join(problems)


def test_the_message_check_reports_a_missing_dependency(tmp_path):
    pkg = tmp_path / "demo_msgs"
    (pkg / "msg").mkdir(parents=True)
    (pkg / "msg" / "Thing.msg").write_text("Header header  # stamp\ngeometry_msgs/Pose[] poses\nuint8 A=1\n")
    (pkg / "package.xml").write_text("<package format=\"2\"><name>demo_msgs</name><build_depend>message_generation"
                                     "</build_depend><exec_depend>message_runtime</exec_depend><depend>std_msgs"
                                     "</depend><build_depend>geometry_msgs</build_depend></package>")
    (pkg / "CMakeLists.txt").write_text(
        "set(DEPS std_msgs geometry_msgs)  # both\n"
        "find_package(catkin REQUIRED COMPONENTS message_generation ${DEPS})\n"
        "add_message_files(FILES Thing.msg)\ngenerate_messages(DEPENDENCIES std_msgs)\n"
        "catkin_package(CATKIN_DEPENDS message_runtime ${DEPS} INCLUDE_DIRS include)\n")
    assert definition_dependencies(pkg) == {"std_msgs", "geometry_msgs"}
    assert message_problems("demo_msgs", pkg) == [
        "demo_msgs: uses geometry_msgs, missing from package.xml exec_depend/depend",
        "demo_msgs: uses geometry_msgs, missing from generate_messages DEPENDENCIES"]
