"""vmnav_teach_node teaches a path live (README.md, "On a ROS robot"): the
recorded P2 drive (ros_bag_record_teach_drive's bag) played into the node over
a real master (rosbag play: images and odometry only), ~finish called once the
node has received every message, and its memory compared with the one
vmnav-teach --bag makes of the same bag: key images within 10 %, dk within 5 %
(key image by key image when the counts agree, else the path's mean dk). Then
a node stopped with SIGTERM after 5 s of the bag writes its memory too.
Figures are printed ("[figures] ..."); times are printed, not asserted.

    teach_node_bag_test.py NODE TEACH_BIN BAG_WORK_DIR WORK_DIR
"""
import json
import os
import shutil
import subprocess
import sys
import threading
import time

import yaml

from ros_harness import RosHarness

PATH = "P2"
IMAGE, ODOM = "/camera/image_raw", "/odom"


def load_path(d):
    with open(os.path.join(d, "memory.yaml")) as f:
        m = yaml.safe_load(f)["vmnav_memory"]
    keys = {k["id"]: k for k in m["key_images"]}
    return {p["name"]: [keys[i] for i in p["key_ids"]] for p in m["paths"]}


def main():
    node_exe, teach, bag_work, work = sys.argv[1:5]
    bag = os.path.join(bag_work, "bags", PATH + ".bag")
    failures = []

    def check(ok, what):
        print(("ok: " if ok else "FAIL: ") + what, flush=True)
        if not ok:
            failures.append(what)

    os.makedirs(work, exist_ok=True)
    ref_dir, node_dir = os.path.join(work, "memory_teach_" + PATH), os.path.join(work, "memory_node_" + PATH)
    for d in (ref_dir, node_dir):
        shutil.rmtree(d, ignore_errors=True)
    t0 = time.monotonic()
    p = subprocess.run([teach, "--bag", bag, "--image-topic", IMAGE, "--odom-topic", ODOM, "--camera", "perspective",
                        "--out", ref_dir], stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    print("[timing] vmnav-teach --bag %s: %.1f s" % (PATH, time.monotonic() - t0))
    if p.returncode != 0:
        print("FAIL: vmnav-teach --bag: " + p.stderr)
        return 1

    import rosbag
    with rosbag.Bag(bag) as b:
        n_images, n_odom = b.get_message_count([IMAGE]), b.get_message_count([ODOM])

    with RosHarness(work) as ros:
        import rospy
        from std_msgs.msg import String
        from std_srvs.srv import Trigger

        rospy.init_node("vmnav_teach_node_test", disable_signals=True)
        status, cond = {}, threading.Condition()

        def on_status(msg):
            with cond:
                status.clear()
                status.update(json.loads(msg.data))
                cond.notify_all()

        rospy.Subscriber("/vmnav_teach_node/status", String, on_status)
        node = ros.start([node_exe, "image:=" + IMAGE, "odom:=" + ODOM, "_memory:=" + node_dir,
                          "_path_name:=" + PATH, "_camera:=perspective"], "teach_node")
        t0 = time.monotonic()
        player = ros.start(["rosbag", "play", "-q", "--wait-for-subscribers", bag, "--topics", IMAGE, ODOM],
                           "rosbag_play")
        check(player.wait() == 0, "rosbag play exited with 0")
        # Every message received (a hang guard, not a timed bound).
        with cond:
            done = cond.wait_for(lambda: status.get("images") == n_images and status.get("odometry") == n_odom,
                                 timeout=300)
        print("[figures] node received %s of %d images, %s of %d odometry samples"
              % (status.get("images"), n_images, status.get("odometry"), n_odom))
        check(done, "the node received every image and odometry sample of the bag")
        rospy.wait_for_service("/vmnav_teach_node/finish", timeout=30)
        res = rospy.ServiceProxy("/vmnav_teach_node/finish", Trigger)()
        print("[timing] play and teach in the node: %.1f s" % (time.monotonic() - t0))
        check(res.success, "~finish: " + res.message)
        rc = node.wait(120)
        check(rc == 0, "the node exited with 0 after ~finish (got %s)" % rc)
        if rc != 0 or not res.success:
            sys.stderr.write(ros.log_of("teach_node")[-3000:])

        # SIGTERM after the first seconds of the bag: the node writes its memory too.
        term_dir = os.path.join(work, "memory_node_sigterm")
        shutil.rmtree(term_dir, ignore_errors=True)
        with cond:
            status.clear()
        node = ros.start([node_exe, "image:=" + IMAGE, "odom:=" + ODOM, "_memory:=" + term_dir,
                          "_path_name:=" + PATH, "_camera:=perspective"], "teach_node_sigterm")
        player = ros.start(["rosbag", "play", "-q", "--wait-for-subscribers", "-u", "5", bag, "--topics", IMAGE,
                            ODOM], "rosbag_play_sigterm")
        check(player.wait() == 0, "rosbag play -u 5 exited with 0")
        with cond:
            cond.wait_for(lambda: status.get("images", 0) > 0 and status.get("odometry", 0) > 0, timeout=120)
        rc = ros.stop(node, grace=120)
        check(rc == 0, "the node exited with 0 on SIGTERM (got %s)" % rc)
        term_keys = len(load_path(term_dir)[PATH]) if os.path.isfile(os.path.join(term_dir, "memory.yaml")) else 0
        print("[figures] SIGTERM after 5 s of the bag: %d key images written" % term_keys)
        check(term_keys >= 2, "SIGTERM: the memory of the path so far written")

    if failures:
        return 1
    ref, got = load_path(ref_dir)[PATH], load_path(node_dir)[PATH]
    count_dev = abs(len(got) - len(ref)) / len(ref)
    if len(ref) == len(got):
        dk_dev = max(abs(g["dk"] - r["dk"]) / r["dk"] for r, g in zip(ref, got))
        how = "max per key image"
    else:
        mr, mg = sum(k["dk"] for k in ref) / len(ref), sum(k["dk"] for k in got) / len(got)
        dk_dev = abs(mg - mr) / mr
        how = "mean"
    print("[figures] %s: node %d key images, vmnav-teach --bag %d (%.1f %%); dk deviation (%s) %.2f %%"
          % (PATH, len(got), len(ref), 100 * count_dev, how, 100 * dk_dev))
    check(count_dev <= 0.10, "key images within 10 %")
    check(dk_dev <= 0.05, "dk within 5 %")
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
