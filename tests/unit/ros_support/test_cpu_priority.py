"""ros_support.cpu_priority: a child process raises its priority; the kernel's view of it is read back."""
import os
import subprocess
import sys

import pytest

from ros_support.cpu_priority import raise_priority

CHILD = ("import os, sys, time; from ros_support.cpu_priority import raise_priority; "
         "print(raise_priority(int(sys.argv[1])), flush=True); time.sleep(30)")


def run_child(nice):
    """A child (own session, as roslaunch starts nodes) that calls raise_priority(nice); (its line, its pid, proc)."""
    proc = subprocess.Popen([sys.executable, "-c", CHILD, str(nice)], stdout=subprocess.PIPE, text=True,
                            start_new_session=True)
    return proc.stdout.readline().strip(), proc.pid, proc


@pytest.mark.parametrize("nice", [-20, 5])
def test_the_thread_and_its_autogroup_get_the_nice_value(nice):
    if nice < 0 and os.geteuid() != 0:
        pytest.skip("a negative nice value needs root")
    line, pid, proc = run_child(nice)
    try:
        assert "CPU priority: nice %d" % nice in line, line
        assert os.getpriority(os.PRIO_PROCESS, pid) == nice
        if os.path.exists("/proc/%d/autogroup" % pid):
            with open("/proc/%d/autogroup" % pid) as f:
                assert f.read().split()[-1] == str(nice)
    finally:
        proc.kill()
        proc.wait()


def test_a_value_out_of_range_is_refused():
    with pytest.raises(ValueError, match="-20..19"):
        raise_priority(-21)
