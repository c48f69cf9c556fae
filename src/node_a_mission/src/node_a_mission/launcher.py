"""The mission launcher: runs launch/mission.launch headless and exits with the mission's outcome.

roslaunch exits 0 even when the required Node A failed, so this wrapper reads the mission report Node A writes
(``<report>.json``) and exits 0 when every object was placed, 1 when the mission failed (printing Node A's one-line
reason), 2 for bad arguments or a run that ended without a report, 3 on timeout. Each run gets its own ROS master
on a free port, so runs never share one.
"""
import argparse
import json
import os
import signal
import socket
import subprocess
import sys
import time

LAUNCH_ARGS = {"gui": "bool", "rviz": "bool", "seed": "int", "place_mode": ("fixed", "laser"), "rtf": "float",
               "record": "bool", "report": "path"}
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
        if kind == "path":
            value = os.path.abspath(os.path.expanduser(value))
        out[name] = value
    return out


def outcome(report_json, returncode):
    """(exit code, one-line message) from the report file Node A wrote (or its absence)."""
    try:
        with open(report_json) as f:
            report = json.load(f)
    except (OSError, ValueError) as err:
        return EXIT_USAGE, ("mission ended without a readable report (%s; roslaunch exit code %s): see the log above"
                            % (err, returncode))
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
    return os.path.abspath(os.path.join(pkg, "..", "..", "launch", "mission.launch"))


def run(argv=None):
    parser = argparse.ArgumentParser(
        prog="run_mission", description="Run the TIAGo pick-and-place mission headless; exit 0 when every object "
        "is placed, non-zero with a one-line reason otherwise.",
        epilog="launch arguments (name:=value): gui, rviz, seed, place_mode (fixed|laser), rtf, record, report")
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
    report_json = args["report"] + ".json"
    if os.path.exists(report_json):
        os.remove(report_json)
    port = opts.port or free_port()
    env = dict(os.environ, ROS_MASTER_URI="http://localhost:%d" % port)
    cmd = ["roslaunch", "-p", str(port), launch_file()] + ["%s:=%s" % kv for kv in sorted(args.items())]
    out = open(opts.log, "w") if opts.log else None
    proc = subprocess.Popen(cmd, env=env, stdout=out, stderr=subprocess.STDOUT if out else None,
                            start_new_session=True)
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
        if out:
            out.close()
    code, message = outcome(report_json, proc.returncode)
    print("run_mission: %s" % message, file=sys.stdout if code == EXIT_OK else sys.stderr)
    return code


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
