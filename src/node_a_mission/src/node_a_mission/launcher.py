"""The mission launcher: runs node_a_mission's mission.launch headless and exits with the mission's outcome.

It runs the launch in its own process through roslaunch's API (ROSLaunchParent, with a ROS master of its own on a
free port, so runs never share one) and ends it when Node A's process ends, so a finished mission is a clean
shutdown and not a "required process has died". What a person sees: one line per mission phase (Node A's
``/mission/progress``), then the summary table, the report's path and the outcome. roslaunch's own output and that of
the nodes go to a log file (``--log``, default under ~/.ros/log), or also to the terminal with ``--verbose``; it
is read on the way for FATAL lines, so a node that ended the run (e.g. sim_node refusing a world file) is named.
Exit 0 when every object was placed, 1 when the mission failed (Node A's one-line reason, or the FATAL line of
the node that ended the run), 2 for bad arguments or a run that ended without a report or a reason, 3 on timeout.
"""
import argparse
import json
import os
import re
import socket
import sys
import threading
import time

from node_a_mission.report_paths import report_paths

LAUNCH_ARGS = {"gui": "bool", "rviz": "bool", "seed": "int", "place_mode": ("fixed", "laser"), "rtf": "float",
               "record": "bool", "report": "path", "world_file": "path", "localization": "bool",
               "layout": ("course", "random"),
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


def outcome(report_json, fatals=()):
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
        return EXIT_USAGE, "mission ended without a readable report (%s): see the log" % err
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


def default_log_path(port):
    """``~/.ros/log/run_mission_<date-time>_<port>.log`` (ROS_LOG_DIR when set)."""
    log_dir = os.environ.get("ROS_LOG_DIR") or os.path.join(os.environ.get("ROS_HOME") or os.path.expanduser(
        "~/.ros"), "log")
    os.makedirs(log_dir, exist_ok=True)
    return os.path.join(log_dir, "run_mission_%s_%d.log" % (time.strftime("%Y%m%d-%H%M%S"), port))


def run(argv=None):
    parser = argparse.ArgumentParser(
        prog="run_mission", description="Run the TIAGo pick-and-place mission headless; exit 0 when every object "
        "is placed, non-zero with a one-line reason otherwise.",
        epilog="launch arguments (name:=value): gui, rviz, seed, place_mode (fixed|laser), rtf, record, report, "
        "world_file, layout (course|random), localization (true|false), and the faults laser_noise, camera_drop_rate, tag_jitter, "
        "laser_spurious, grasp_slip_prob, odom_drift")
    parser.add_argument("args", nargs="*", help="mission.launch arguments as name:=value")
    parser.add_argument("--timeout", type=float, default=1800.0, help="wall seconds before giving up (1800)")
    parser.add_argument("--port", type=int, default=0, help="ROS master port (default: a free one)")
    parser.add_argument("--log", default="", help="file for roslaunch's and the nodes' output "
                        "(default ~/.ros/log/run_mission_<time>_<port>.log)")
    parser.add_argument("--verbose", action="store_true", help="show roslaunch's and the nodes' output too")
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
    log_path = os.path.abspath(opts.log) if opts.log else default_log_path(port)
    os.environ["ROS_MASTER_URI"] = "http://localhost:%d" % port
    console = os.fdopen(os.dup(1), "w", buffering=1)
    capture = OutputCapture(log_path, console if opts.verbose else None)
    launch_error = None
    try:
        ended = _run_launch(launch_file(), args, port, opts.timeout, console if not opts.verbose else None)
    except LaunchError as err:
        launch_error = err
    finally:
        capture.close()
    if launch_error is not None:
        print("run_mission: %s (log: %s)" % (launch_error, log_path), file=sys.stderr)
        return EXIT_USAGE
    if ended == "timeout":
        print("run_mission: mission timed out after %.0f s (wall); log: %s" % (opts.timeout, log_path),
              file=console)
        return EXIT_TIMEOUT
    code, message = outcome(report_json, capture.fatals)
    _print_summary(report_json, log_path, console)
    print("run_mission: %s" % message, file=console if code == EXIT_OK else sys.stderr)
    console.close()
    return code


class OutputCapture:
    """Sends this process's stdout and stderr (where roslaunch and its screen nodes write) through a pipe into
    ``log_path`` and, when given, ``echo``; collects the FATAL messages on the way. :meth:`close` restores them."""

    def __init__(self, log_path, echo=None):
        self.fatals, self.echo = [], echo
        self.log = open(log_path, "w", buffering=1)
        sys.stdout.flush()
        sys.stderr.flush()
        self._saved = os.dup(1), os.dup(2)
        read_fd, write_fd = os.pipe()
        os.dup2(write_fd, 1)
        os.dup2(write_fd, 2)
        os.close(write_fd)
        self._reader = threading.Thread(target=self._copy, args=(os.fdopen(read_fd, errors="replace"),),
                                        daemon=True)
        self._reader.start()

    def _copy(self, stream):
        for line in stream:
            self.log.write(line)
            if self.echo is not None:
                self.echo.write(line)
            msg = fatal_line(line)
            if msg:
                self.fatals.append(msg)

    def close(self):
        sys.stdout.flush()
        sys.stderr.flush()
        os.dup2(self._saved[0], 1)
        os.dup2(self._saved[1], 2)
        for fd in self._saved:
            os.close(fd)
        self._reader.join(5.0)     # ends at EOF: the launched processes have closed their copies of the pipe
        self.log.close()


class LaunchError(RuntimeError):
    """roslaunch refused the launch before starting anything (e.g. an include that is missing); one line."""


def _run_launch(path, args, port, timeout, progress_out):
    """Run the launch file ``path`` (mission.launch) with ``args`` until Node A's process ends (``"ended"``),
    roslaunch shuts down by itself (a required node died, or SIGINT: ``"shutdown"``) or ``timeout`` wall seconds
    pass (``"timeout"``); then shut it down. Node A's progress lines go to ``progress_out`` (None: not printed).

    A required node that dies while roslaunch is still starting the others ends the start itself ("cannot add
    process ... after process monitor has been shut down"): that is a ``"shutdown"`` too, whose FATAL line says why.

    :raises LaunchError: the launch files cannot be loaded."""
    import roslaunch
    import roslaunch.core
    import roslaunch.parent
    import roslaunch.rlutil

    watch = _NodeAWatch()
    launch_args = ["%s:=%s" % kv for kv in sorted(dict(args, node_a_required="false").items())]
    run_id = roslaunch.rlutil.get_or_generate_uuid(None, False)   # no master yet: a new run id
    roslaunch.configure_logging(run_id)
    parent = roslaunch.parent.ROSLaunchParent(run_id, [(path, launch_args)], port=port,
                                              process_listeners=[watch])
    try:
        parent.start()
    except roslaunch.core.RLException as err:
        died_early = parent.pm is not None and parent.pm.is_shutdown
        parent.shutdown()
        if died_early:      # a required node (sim_node refusing its world file) ended the launch while it started
            return "shutdown"
        raise LaunchError("cannot start %s: %s" % (os.path.basename(path), " ".join(str(err).split()))) from None
    listener = _ProgressListener(progress_out) if progress_out is not None else None
    deadline, ended = time.time() + timeout, "ended"
    try:
        while not watch.ended.is_set():
            parent.spin_once()
            if parent.pm.is_shutdown:
                ended = "shutdown"
                break
            if time.time() > deadline:
                ended = "timeout"
                break
            time.sleep(0.1)
    finally:
        if listener is not None:
            listener.close()
        parent.shutdown()
    return ended


class _NodeAWatch:
    """A roslaunch process listener that notes when Node A's process (named ``node_a-N``) ends."""

    def __init__(self):
        self.ended = threading.Event()

    def process_died(self, name, exit_code):
        if name.split("-")[0] == "node_a":
            self.ended.set()


class _ProgressListener:
    """Prints Node A's ``/mission/progress`` lines as they come, from a ROS node in this process."""

    def __init__(self, out):
        import rospy
        from std_msgs.msg import String

        from node_a_mission.progress import TOPIC
        self.out = out
        rospy.init_node("run_mission", anonymous=True, disable_signals=True, disable_rosout=True)
        self.sub = rospy.Subscriber(TOPIC, String, self._on_line, queue_size=50)

    def _on_line(self, msg):
        self.out.write(msg.data + "\n")

    def close(self):
        self.sub.unregister()


def _print_summary(report_json, log_path, out):
    """The report's summary table and where the report and the log are."""
    from node_a_mission.report_summary import summary_table
    try:
        with open(report_json) as f:
            report = json.load(f)
    except (OSError, ValueError):
        print("run_mission: no report at %s; log: %s" % (report_json, log_path), file=out)
        return
    print(summary_table(report), file=out)
    json_path, png_path, timeline_path = report_paths(report_json)
    print("report: %s (%s, %s)\nlog: %s" % (json_path, png_path, timeline_path, log_path), file=out)
