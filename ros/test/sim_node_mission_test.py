"""The default mission over ROS topics, node against node: vmnav_sim_node
(lock-step, /use_sim_time) against vmnav_navigate_node on the closed-loop
fixture's perspective memory, over a real master. The robot must end within
2 cm and 1 deg of the goal; the sim node's summary.json is compared with the
in-process mission's (vmnav-navigate, same memory and defaults): both are
printed. Lock-step makes the run the in-process loop (one frame, one step, one
command), and what crosses the topics is exact but for the odometry's yaw (a
quaternion) and the stamps (ros::Time, ns), which round by an ulp or so: the
runs are not bit-identical (measured: 1874 frames against 1869, final errors
0.03 mm and 0.0002 deg apart), so the route must be the same and the final
errors equal within 1 mm and 0.05 deg. The node's time per image over
Navigator::step is printed.

    sim_node_mission_test.py SIM_NODE NAVIGATE_NODE VMNAV_NAVIGATE MEMORY WORK_DIR
"""
import json
import os
import subprocess
import sys
import threading
import time

from ros_harness import RosHarness

GOAL = "P1:2"            # vmnav-navigate's default goal in the simulator
MAX_POSITION = 0.02      # (m) acceptance
MAX_HEADING = 1.0        # (deg) acceptance
SAME_POSITION = 1e-3     # (m) node against node vs in-process
SAME_HEADING = 0.05      # (deg)
FIELDS = ("success", "stop_reason", "frames", "route_keyimages", "relocalizations", "distance_m",
          "final_position_error_m", "final_heading_error_deg", "final_longitudinal_error_m",
          "final_lateral_error_m", "max_lateral_error_m", "rms_lateral_error_m", "mission_time_s")


def main():
    sim_exe, nav_exe, navigate_app, memory, work = sys.argv[1:6]
    failures = []

    def check(ok, what):
        print(("ok: " if ok else "FAIL: ") + what, flush=True)
        if not ok:
            failures.append(what)

    os.makedirs(work, exist_ok=True)
    inproc_dir = os.path.join(work, "inprocess")
    t = time.monotonic()
    subprocess.run([navigate_app, "--memory", memory, "--goal", GOAL, "--out", inproc_dir], check=False,
                   stdout=subprocess.DEVNULL)
    inproc = json.load(open(os.path.join(inproc_dir, "summary.json")))
    print("in-process mission: %.1f s wall" % (time.monotonic() - t), flush=True)

    with RosHarness(work) as ros:
        import rosgraph
        import rospy
        from std_msgs.msg import String
        rosgraph.Master("/vmnav_test").setParam("/use_sim_time", True)
        rospy.init_node("vmnav_sim_node_test", disable_signals=True)
        steps, lock = [], threading.Lock()

        def on_status(msg):
            if '"node_ms"' in msg.data:
                with lock:
                    steps.append(json.loads(msg.data))

        rospy.Subscriber("/vmnav_navigate_node/status", String, on_status, queue_size=100)
        out_dir = os.path.join(ros.work_dir, "ros_run")
        topics = ["image:=/camera/image_raw", "odom:=/odom", "cmd_vel:=/cmd_vel", "camera_info:=/camera/camera_info"]
        nav = ros.start([nav_exe, "_memory:=" + memory, "_goal:=" + GOAL, "_odometry_wait:=1.0"] + topics,
                        "vmnav_navigate_node")
        sim = ros.start([sim_exe, "_memory:=" + memory, "_out:=" + out_dir, "_lockstep:=true",
                         "navigator_status:=/vmnav_navigate_node/status"] + topics, "vmnav_sim_node")
        t = time.monotonic()
        summary_path = os.path.join(out_dir, "summary.json")
        deadline = t + 900.0
        while not os.path.exists(summary_path):
            for name, p in (("vmnav_sim_node", sim), ("vmnav_navigate_node", nav)):
                if p.poll() is not None:
                    raise RuntimeError("%s exited with %s:\n%s" % (name, p.returncode, ros.log_of(name)[-3000:]))
            if time.monotonic() > deadline:
                raise RuntimeError("no summary.json within 900 s:\n" + ros.log_of("vmnav_sim_node")[-3000:])
            time.sleep(0.2)
        time.sleep(0.2)
        wall = time.monotonic() - t
        node = json.load(open(summary_path))
        print("node against node: %.1f s wall" % wall, flush=True)

        print("%-30s %22s %22s" % ("summary.json", "node against node", "in-process"))
        for f in FIELDS:
            print("%-30s %22s %22s" % (f, node.get(f), inproc.get(f)))
        check(node["success"] and node["stop_reason"] == "goal_reached",
              "node against node: goal reached (%s)" % node["stop_reason"])
        check(node["has_ground_truth"], "evaluated on the ground truth")
        check(node["final_position_error_m"] <= MAX_POSITION,
              "final position error %.4f m <= %.2f m" % (node["final_position_error_m"], MAX_POSITION))
        check(node["final_heading_error_deg"] <= MAX_HEADING,
              "final heading error %.4f deg <= %.1f deg" % (node["final_heading_error_deg"], MAX_HEADING))
        dp = abs(node["final_position_error_m"] - inproc["final_position_error_m"])
        dh = abs(node["final_heading_error_deg"] - inproc["final_heading_error_deg"])
        identical = all(node.get(f) == inproc.get(f) for f in FIELDS)
        print("node against node vs in-process: final position differs by %.3g m, heading by %.3g deg; "
              "the figures above are %s" % (dp, dh, "identical" if identical else "not all identical"), flush=True)
        check(dp <= SAME_POSITION and dh <= SAME_HEADING,
              "final errors as in-process (within %.0e m, %.0e deg)" % (SAME_POSITION, SAME_HEADING))
        check(node["route_keyimages"] == inproc["route_keyimages"] and
              node["relocalizations"] == inproc["relocalizations"],
              "the same route and relocalizations as in-process (frames %d and %d)"
              % (node["frames"], inproc["frames"]))

        with lock:
            wall_over = sorted(x["node_ms"] - x["frame_ms"] for x in steps)
            cpu = sorted(x["node_cpu_ms"] for x in steps)
        if steps:
            print("navigate node's time per image over Navigator::step, %d images: wall median %.3f ms "
                  "(max %.3f), CPU median %.3f ms (max %.3f)"
                  % (len(steps), wall_over[len(wall_over) // 2], wall_over[-1], cpu[len(cpu) // 2], cpu[-1]),
                  flush=True)
        for name, p in (("vmnav_sim_node", sim), ("vmnav_navigate_node", nav)):
            rc = ros.stop(p)
            check(rc == 0, "%s exits 0 on SIGTERM (got %s)" % (name, rc))
        if failures:
            for name in ("vmnav_sim_node", "vmnav_navigate_node"):
                sys.stderr.write("---- %s ----\n%s\n" % (name, ros.log_of(name)[-3000:]))
        rospy.signal_shutdown("done")
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
