"""What every test of label `ros` needs: its own master on a free port, a
scratch ROS_HOME, and every process it started stopped at the end (SIGTERM,
then SIGKILL after a grace period). No catkin, no roslaunch.

    with RosHarness(work_dir) as ros:
        ros.start([...node...], "node")   # env carries ROS_MASTER_URI etc.
"""
import os
import shutil
import signal
import socket
import subprocess
import sys
import tempfile
import time


def free_port():
    with socket.socket(socket.AF_INET, socket.SOCK_STREAM) as s:
        s.bind(("localhost", 0))
        return s.getsockname()[1]


class RosHarness:
    def __init__(self, work_dir):
        os.makedirs(work_dir, exist_ok=True)
        self.work_dir = tempfile.mkdtemp(prefix="ros-", dir=work_dir)
        self.port = free_port()
        self.env = dict(os.environ)
        self.env.update({
            "ROS_MASTER_URI": "http://localhost:%d" % self.port,
            "ROS_HOSTNAME": "localhost",
            "ROS_HOME": os.path.join(self.work_dir, "ros_home"),
            "ROS_LOG_DIR": os.path.join(self.work_dir, "log"),
            "ROSCONSOLE_STDOUT_LINE_BUFFERED": "1",
            "PYTHONUNBUFFERED": "1",
        })
        self.env.pop("ROS_IP", None)
        self.procs = []  # (name, Popen, log file)

    def __enter__(self):
        # A timeout of ctest (SIGTERM) still stops everything started here.
        signal.signal(signal.SIGTERM, lambda *_: sys.exit(143))
        # This process talks to the master too (rospy).
        for k in ("ROS_MASTER_URI", "ROS_HOSTNAME", "ROS_HOME", "ROS_LOG_DIR"):
            os.environ[k] = self.env[k]
        self.start(["rosmaster", "--core", "-p", str(self.port)], "rosmaster")
        import rosgraph
        master = rosgraph.Master("/vmnav_test_harness", master_uri=self.env["ROS_MASTER_URI"])
        deadline = time.monotonic() + 20.0
        while not master.is_online():
            if time.monotonic() > deadline:
                raise RuntimeError("rosmaster did not come up on port %d" % self.port)
            if self.procs[0][1].poll() is not None:
                raise RuntimeError("rosmaster exited with %s" % self.procs[0][1].returncode)
            time.sleep(0.1)
        return self

    def start(self, argv, name):
        log = open(os.path.join(self.work_dir, name + ".log"), "w")
        p = subprocess.Popen(argv, env=self.env, stdout=log, stderr=subprocess.STDOUT, start_new_session=True)
        self.procs.append((name, p, log))
        return p

    def stop(self, p, grace=5.0):
        """SIGTERM, then SIGKILL after `grace` s; the exit code."""
        if p.poll() is None:
            p.send_signal(signal.SIGTERM)
            try:
                p.wait(grace)
            except subprocess.TimeoutExpired:
                p.kill()
                p.wait()
        return p.returncode

    def log_of(self, name):
        path = os.path.join(self.work_dir, name + ".log")
        return open(path).read() if os.path.exists(path) else ""

    def __exit__(self, *exc):
        # Nodes first, the master last.
        for name, p, log in reversed(self.procs):
            self.stop(p)
            log.close()
        if exc[0] is not None:
            for name, _, _ in self.procs:
                sys.stderr.write("---- %s.log ----\n%s\n" % (name, self.log_of(name)[-4000:]))
        else:
            shutil.rmtree(self.work_dir, ignore_errors=True)
        return False
