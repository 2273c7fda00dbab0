"""vmnav_navigate_node's safe stop over a real master: while images and
odometry flow it drives (status "running", non-zero Twists); when the image
topic, or the odometry, goes silent it publishes a zero Twist within 0.5 s;
~stop stops it and
~restart starts a new mission; when it is shut down (SIGTERM) it publishes a
zero Twist within 0.5 s as well. The camera comes from a CameraInfo and ~rMc;
the node's time per image over Navigator::step is printed (wall) and its CPU
time per image printed (a performance figure, not asserted).

    navigate_node_stop_test.py NODE MEMORY_TOOL WORK_DIR
"""
import json
import os
import subprocess
import sys
import threading
import time

from ros_harness import RosHarness

BOUND = 0.5  # (s) zero Twist after the silence, after the signal


def read_pgm(path):
    data = open(path, "rb").read()
    fields, pos = [], 0
    while len(fields) < 4:  # magic, width, height, maxval
        while data[pos:pos + 1].isspace():
            pos += 1
        start = pos
        while not data[pos:pos + 1].isspace():
            pos += 1
        fields.append(data[start:pos])
    assert fields[0] == b"P5", path
    return int(fields[1]), int(fields[2]), data[pos + 1:]


def main():
    node_exe, memory_tool, work = sys.argv[1:4]
    failures = []

    def check(ok, what):
        print(("ok: " if ok else "FAIL: ") + what, flush=True)
        if not ok:
            failures.append(what)

    with RosHarness(work) as ros:
        subprocess.run([memory_tool, ros.work_dir], check=True)
        width, height, pixels = read_pgm(os.path.join(ros.work_dir, "key_0.pgm"))

        import rospy
        from geometry_msgs.msg import Twist
        from nav_msgs.msg import Odometry
        from sensor_msgs.msg import Image
        from std_msgs.msg import String

        rospy.init_node("vmnav_navigate_node_test", disable_signals=True)
        twists, statuses, lock = [], [], threading.Lock()

        def on_twist(msg):
            with lock:
                twists.append((time.monotonic(), msg.linear.x, msg.angular.z))

        def on_status(msg):
            with lock:
                statuses.append((time.monotonic(), msg.data))

        rospy.Subscriber("/cmd_vel", Twist, on_twist, tcp_nodelay=True)
        rospy.Subscriber("/vmnav_navigate_node/status", String, on_status)
        image_pub = rospy.Publisher("/image", Image, queue_size=1, tcp_nodelay=True)
        odom_pub = rospy.Publisher("/odom", Odometry, queue_size=10, tcp_nodelay=True)

        # The intrinsics from a (latched) CameraInfo, rMc from parameters.
        from sensor_msgs.msg import CameraInfo
        info_pub = rospy.Publisher("/camera_info", CameraInfo, queue_size=1, latch=True)
        info = CameraInfo()
        info.width, info.height = width, height
        info.K = [421.5, 0.0, 319.5, 0.0, 421.5, 239.5, 0.0, 0.0, 1.0]
        info.distortion_model, info.D = "plumb_bob", [0.0] * 5
        info_pub.publish(info)

        node = ros.start([node_exe, "_memory:=" + os.path.join(ros.work_dir, "memory"), "_goal:=P0:-1",
                          "_use_camera_info:=true", "_rMc/translation:=[0.12, 0.0, 0.30]",
                          "_rMc/rotation:=[0, 0, 1, -1, 0, 0, 0, -1, 0]"],
                         "vmnav_navigate_node")
        # Publishers lose their first messages unless they wait for subscribers.
        deadline = time.monotonic() + 60.0
        while image_pub.get_num_connections() == 0 or odom_pub.get_num_connections() == 0:
            if node.poll() is not None or time.monotonic() > deadline:
                raise RuntimeError("the node did not subscribe (exit %s)" % node.poll())
            time.sleep(0.05)

        stop_odometry = threading.Event()
        pause_odometry = threading.Event()

        def odometry_loop():
            while not stop_odometry.is_set():
                if pause_odometry.is_set():
                    time.sleep(0.02)
                    continue
                o = Odometry()
                o.header.stamp = rospy.Time.now()
                o.header.frame_id = "odom"
                o.pose.pose.orientation.w = 1.0
                odom_pub.publish(o)
                time.sleep(0.02)

        threading.Thread(target=odometry_loop, daemon=True).start()

        def images(seconds):
            end = time.monotonic() + seconds
            last = None
            while time.monotonic() < end:
                m = Image()
                m.header.stamp = rospy.Time.now()
                m.height, m.width, m.encoding, m.step, m.data = height, width, "mono8", width, pixels
                image_pub.publish(m)
                last = time.monotonic()
                time.sleep(1.0 / 15)
            return last

        def twists_after(t):
            with lock:
                return [x for x in twists if x[0] > t]

        def last_status():
            with lock:
                return statuses[-1][1] if statuses else ""

        deadline = time.monotonic() + 5.0
        while "goal key image" not in ros.log_of("vmnav_navigate_node") and time.monotonic() < deadline:
            time.sleep(0.05)
        started = ros.log_of("vmnav_navigate_node")
        check("camera camera_info 640x480 at (0.120, 0.000, 0.300) m" in started,
              "camera from camera_info, rMc from ~rMc: " + started.strip()[:300])
        t0 = time.monotonic()
        last_image = images(2.0)
        time.sleep(0.05)
        driving = twists_after(t0)
        check(any(v != 0.0 for _, v, _ in driving), "non-zero Twists while images flow (%d Twists)" % len(driving))
        check('"state":"running"' in last_status(), "running before the silence: " + last_status()[:200])

        # The node's own time per image over the navigator's step (median),
        # printed, not asserted: timings are performance figures (README, "On a
        # ROS robot"), not behaviour; the test checks only that they were measured.
        with lock:
            steps = [json.loads(d) for _, d in statuses if '"node_ms"' in d]
        wall = sorted(x["node_ms"] - x["frame_ms"] for x in steps)
        cpu = sorted(x["node_cpu_ms"] for x in steps)
        if steps:
            print("node time per image over Navigator::step, %d images: wall median %.3f ms (max %.3f), "
                  "CPU median %.3f ms (max %.3f)" % (len(steps), wall[len(wall) // 2], wall[-1],
                                                     cpu[len(cpu) // 2], cpu[-1]), flush=True)
        check(bool(cpu) and all(c >= 0.0 for c in cpu), "the node reports its time per image in the status")

        # The image topic goes silent; odometry goes on.
        time.sleep(1.2)
        after = twists_after(last_image)
        zeros = [t for t, v, w in after if v == 0.0 and w == 0.0]
        check(bool(zeros) and zeros[0] - last_image <= BOUND,
              "zero Twist %.3f s after the last image (bound %.1f s)"
              % ((zeros[0] - last_image) if zeros else -1, BOUND))
        late = [x for x in after if x[0] > last_image + BOUND]
        check(all(v == 0.0 and w == 0.0 for _, v, w in late), "only zero Twists after that (%d)" % len(late))
        check('"reason":"image_timeout"' in last_status(), "status names image_timeout: " + last_status()[:200])

        # Images again: it drives again; then the node is shut down.
        images(1.0)
        resumed = '"state":"running"' in last_status()
        check(resumed, "running again when images come back: " + last_status()[:200])
        # ~stop: a zero Twist at once, and nothing but zeros while images flow;
        # ~restart: a new mission that drives again.
        from std_srvs.srv import Trigger
        rospy.wait_for_service("/vmnav_navigate_node/stop", 10.0)
        t_stop = time.monotonic()
        reply = rospy.ServiceProxy("/vmnav_navigate_node/stop", Trigger)()
        check(reply.success and reply.message == "stopped", "~stop answers: %s" % reply.message)
        images(1.0)
        # A step that ran before the stop may still send its command, before the zero.
        after = twists_after(t_stop)
        first_zero = next((i for i, (_, v, w) in enumerate(after) if v == 0.0 and w == 0.0), None)
        check(first_zero is not None and first_zero <= 1 and after[first_zero][0] - t_stop <= BOUND and
              all(v == 0.0 and w == 0.0 for _, v, w in after[first_zero:]),
              "after ~stop, a zero Twist %.3f s after the call, then only zeros (%d Twists)"
              % ((after[first_zero][0] - t_stop) if first_zero is not None else -1, len(after)))
        check('"state":"stopped"' in last_status(), "status stopped: " + last_status()[:200])
        t_restart = time.monotonic()
        reply = rospy.ServiceProxy("/vmnav_navigate_node/restart", Trigger)()
        check(reply.success, "~restart answers: %s" % reply.message)
        images(1.5)
        check(any(v != 0.0 for _, v, _ in twists_after(t_restart)), "it drives again after ~restart")
        check('"state":"running"' in last_status() and '"frames":' in last_status(),
              "running after ~restart: " + last_status()[:200])

        # Odometry goes silent while images flow: zeros within the bound.
        pause_odometry.set()
        t_pause = time.monotonic()
        images(1.0)
        after = twists_after(t_pause)
        zeros = [t for t, v, w in after if v == 0.0 and w == 0.0]
        check(bool(zeros) and zeros[0] - t_pause <= BOUND and
              all(v == 0.0 and w == 0.0 for t, v, w in after if t > t_pause + BOUND),
              "odometry silent: zero Twist %.3f s after its last sample, only zeros after"
              % ((zeros[0] - t_pause) if zeros else -1))
        check('"reason":"odometry_timeout"' in last_status(), "status names odometry_timeout: " + last_status()[:200])
        pause_odometry.clear()
        images(0.5)
        check('"state":"running"' in last_status(), "running again with odometry: " + last_status()[:200])

        t_kill = time.monotonic()
        rc = ros.stop(node)
        time.sleep(0.3)
        after = twists_after(t_kill)
        zeros = [t for t, v, w in after if v == 0.0 and w == 0.0]
        check(bool(zeros) and zeros[0] - t_kill <= BOUND,
              "zero Twist %.3f s after SIGTERM (bound %.1f s)" % ((zeros[0] - t_kill) if zeros else -1, BOUND))
        check(bool(after) and after[-1][1] == 0.0 and after[-1][2] == 0.0, "the last Twist is zero")
        check(rc == 0, "the node exits 0 on SIGTERM (got %s)" % rc)
        stop_odometry.set()
        if failures:
            sys.stderr.write(ros.log_of("vmnav_navigate_node")[-4000:])
        rospy.signal_shutdown("done")
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
