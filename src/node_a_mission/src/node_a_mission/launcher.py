"""The mission launcher: runs node_a_mission's mission.launch headless and exits with the mission's outcome.

roslaunch exits 0 even when the required Node A failed, so this wrapper reads the mission report Node A writes
(``<report>.json``) and exits 0 when every object was placed, 1 when the mission failed (printing Node A's one-line
reason, or the FATAL line of the node that ended the run, e.g. sim_node refusing a world file), 2 for bad arguments
or a run that ended without a report or a reason, 3 on timeout. Each run gets its own ROS master on a free port, so
runs never share one. roslaunch's output is passed through (to the terminal or ``--log``) and read on the way for
FATAL lines.
"""
import argparse
import json
import os
import re
import signal
import socket
import subprocess
import sys
import threading
import time

from node_a_mission.report_paths import report_paths

LAUNCH_ARGS = {"gui": "bool", "rviz": "bool", "seed": "int", "place_mode": ("fixed", "laser"), "rtf": "float",
               "record": "bool", "report": "path", "world_file": "path", "localization": "bool",
               # fault injection (sim/README.md), validated again by sim_node
               "laser_noise": "float", "camera_drop_rate": "float", "tag_jitter": "float", "laser_spurious": "int",
               "grasp_slip_prob": "float", "odom_drift": "float"}
FATAL = re.compile(r"\[FATAL\] \[[^\]]*\]: (.*)")
ANSI = re.compile(r"\x1b\[[0-9;]*m")
EXIT_OK, EXIT_FAILED, EXIT_USAGE, EXIT_TIMEOUT = 0, 1, 2, 3


class UsageError(ValueError):
    pass


def parse_launch_args(items):
    """``name:=value`` items -> dict, validated against :data:`LAUNCH_ARGS`.

    :raises UsageError: unknown name, malformed item, or a value of the wrong kind.
    """
    out = {}
    for item in items:
        if ":=" not in item:
            raise UsageError("expected name:=value, got %r" % item)
        name, value = item.split(":=", 1)
        kind = LAUNCH_ARGS.get(name)
        if kind is None:
            raise UsageError("unknown argument %r (known: %s)" % (name, ", ".join(sorted(LAUNCH_ARGS))))
        if kind == "bool" and value.lower() not in ("true", "false", "1", "0"):
            raise UsageError("%s must be true or false, not %r" % (name, value))
        if kind == "int" and not (value.isdigit()):
            raise UsageError("%s must be an integer >= 0, not %r" % (name, value))
        if kind == "float":
            try:
                if float(value) < 0:
                    raise ValueError
            except ValueError:
                raise UsageError("%s must be a number >= 0, not %r" % (name, value)) from None
        if isinstance(kind, tuple) and value not in kind:
            raise UsageError("%s must be one of %s, not %r" % (name, "/".join(kind), value))
        if kind == "bool":
            value = "true" if value.lower() in ("true", "1") else "false"
        if kind == "path" and value:
            value = os.path.abspath(os.path.expanduser(value))
        out[name] = value
    return out


def fatal_line(line):
    """The message of a rospy FATAL log line (colour codes removed), or None."""
    m = FATAL.search(ANSI.sub("", line))
    return m.group(1).strip() if m else None


def outcome(report_json, returncode, fatals=()):
    """(exit code, one-line message) from the report file Node A wrote (or its absence).

    :param fatals: FATAL messages seen in roslaunch's output, in order; the first that is not Node A's own is the
        reason the run ended early (Node A's report then only says it was cut short).
    """
    other = [f for f in fatals if not f.startswith("node_a:")]
    try:
        with open(report_json) as f:
            report = json.load(f)
    except (OSError, ValueError) as err:
        if other:
            return EXIT_FAILED, "mission failed: %s" % other[0]
        return EXIT_USAGE, ("mission ended without a readable report (%s; roslaunch exit code %s): see the log above"
                            % (err, returncode))
    if not report.get("success") and other:
        return EXIT_FAILED, "mission failed: %s (node_a: %s)" % (other[0], report.get("reason") or "no reason")
    t = report.get("totals", {}).get("mission", {})
    times = "sim %.1f s, wall %.1f s" % (t.get("sim", 0.0), t.get("wall", 0.0))
    if report.get("success"):
        return EXIT_OK, "mission succeeded: objects %s placed (%s mode, %s)" % (
            report.get("ids"), report.get("place_mode"), times)
    return EXIT_FAILED, "mission failed: %s (%s)" % (report.get("reason") or "unknown reason", times)


def free_port():
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


def launch_file():
    import rospkg
    pkg = rospkg.RosPack().get_path("node_a_mission")
    return os.path.join(pkg, "launch", "mission.launch")


def run(argv=None):
    parser = argparse.ArgumentParser(
        prog="run_mission", description="Run the TIAGo pick-and-place mission headless; exit 0 when every object "
        "is placed, non-zero with a one-line reason otherwise.",
        epilog="launch arguments (name:=value): gui, rviz, seed, place_mode (fixed|laser), rtf, record, report, "
        "world_file, localization (true|false), and the faults laser_noise, camera_drop_rate, tag_jitter, laser_spurious, grasp_slip_prob, "
        "odom_drift")
    parser.add_argument("args", nargs="*", help="mission.launch arguments as name:=value")
    parser.add_argument("--timeout", type=float, default=1800.0, help="wall seconds before giving up (1800)")
    parser.add_argument("--port", type=int, default=0, help="ROS master port (default: a free one)")
    parser.add_argument("--log", default="", help="write roslaunch's output to this file instead of the terminal")
    opts = parser.parse_args(argv)
    try:
        args = parse_launch_args(opts.args)
    except UsageError as err:
        print("run_mission: %s" % err, file=sys.stderr)
        return EXIT_USAGE
    args.setdefault("report", os.path.abspath("mission_report"))
    report_json = report_paths(args["report"])[0]
    if os.path.exists(report_json):
        os.remove(report_json)
    port = opts.port or free_port()
    env = dict(os.environ, ROS_MASTER_URI="http://localhost:%d" % port)
    cmd = ["roslaunch", "-p", str(port), launch_file()] + ["%s:=%s" % kv for kv in sorted(args.items())]
    out = open(opts.log, "w") if opts.log else sys.stdout
    proc = subprocess.Popen(cmd, env=env, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, start_new_session=True,
                            text=True, errors="replace", bufsize=1)
    fatals = []
    reader = threading.Thread(target=_pass_through, args=(proc.stdout, out, fatals), daemon=True)
    reader.start()
    deadline = time.time() + opts.timeout
    try:
        while proc.poll() is None:
            if time.time() > deadline:
                _stop(proc)
                print("run_mission: mission timed out after %.0f s (wall)" % opts.timeout, file=sys.stderr)
                return EXIT_TIMEOUT
            time.sleep(0.5)
    except KeyboardInterrupt:
        _stop(proc)
        print("run_mission: interrupted", file=sys.stderr)
        return EXIT_FAILED
    finally:
        reader.join(5.0)
        if out is not sys.stdout:
            out.close()
    code, message = outcome(report_json, proc.returncode, fatals)
    print("run_mission: %s" % message, file=sys.stdout if code == EXIT_OK else sys.stderr)
    return code


def _pass_through(stream, out, fatals):
    """Copy roslaunch's output line by line to ``out``, collecting the FATAL messages into ``fatals``."""
    for line in stream:
        out.write(line)
        out.flush()
        msg = fatal_line(line)
        if msg:
            fatals.append(msg)


def _stop(proc):
    """SIGINT roslaunch's process group (a clean shutdown), then SIGKILL what is left after 30 s."""
    try:
        os.killpg(proc.pid, signal.SIGINT)
        proc.wait(30)
    except subprocess.TimeoutExpired:
        os.killpg(proc.pid, signal.SIGKILL)
        proc.wait()
    except ProcessLookupError:
        pass
