"""Teaching from a bag (README.md, "On a ROS robot"). No rosmaster: bags are
files. Steps, one ctest each (ros/test/CMakeLists.txt):

  record   vmnav-teach on the default world, as the closed-loop fixture runs it,
           with --record-bag: the in-process memory and one bag per path.
  teach    vmnav-teach --bag on those bags; compares its memory with the
           in-process one: key images per path within 10 %, dk within 5 %.
  navigate the default mission in the simulator with the bag-taught memory:
           goal reached within 2 cm and 1 deg.
  replay   vmnav-navigate --bag replays a recorded path offline.
  bad      bad --bag inputs: exit 2, one line on stderr, nothing written.
  segments P1.bag and P2.bag written one after the other into one bag (stamps
           shifted), taught with --segments: the same paths as from the two
           bags (key images and dk); bad segment files exit 2.

Figures are printed ("[figures] ..."); timings are printed, not asserted.

    teach_from_bag_test.py STEP TEACH_BIN NAVIGATE_BIN WORK_DIR
"""
import json
import os
import subprocess
import sys
import time

import yaml

TOPICS = ["--image-topic", "/camera/image_raw", "--odom-topic", "/odom"]
PATHS = ["P0", "P1", "P2"]


def run(cmd, what):
    t0 = time.monotonic()
    p = subprocess.run(cmd, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    print("[timing] %s: %.1f s (exit %d)" % (what, time.monotonic() - t0, p.returncode))
    return p


def check(cond, msg):
    if not cond:
        print("FAIL: " + msg)
        sys.exit(1)


def load_memory(d):
    with open(os.path.join(d, "memory.yaml")) as f:
        m = yaml.safe_load(f)["vmnav_memory"]
    keys = {k["id"]: k for k in m["key_images"]}
    return {p["name"]: [keys[i] for i in p["key_ids"]] for p in m["paths"]}


def step_record(teach, work):
    p = run([teach, "--camera", "perspective", "--out", os.path.join(work, "memory_inprocess"),
             "--record-bag", os.path.join(work, "bags")], "in-process teach with --record-bag")
    sys.stdout.write(p.stdout)
    check(p.returncode == 0, "vmnav-teach --record-bag: " + p.stderr)
    for name in PATHS:
        bag = os.path.join(work, "bags", name + ".bag")
        check(os.path.isfile(bag), "no bag " + bag)
        print("[figures] %s: %.1f MB" % (bag, os.path.getsize(bag) / 1e6))


def step_teach(teach, work):
    bags = []
    for name in PATHS:
        bags += ["--bag", os.path.join(work, "bags", name + ".bag")]
    p = run([teach] + bags + TOPICS + ["--truth-topic", "/ground_truth", "--camera", "perspective",
                                      "--out", os.path.join(work, "memory_bag")], "vmnav-teach --bag")
    sys.stdout.write(p.stdout)
    check(p.returncode == 0, "vmnav-teach --bag: " + p.stderr)
    ref = load_memory(os.path.join(work, "memory_inprocess"))
    bag = load_memory(os.path.join(work, "memory_bag"))
    check(sorted(ref) == sorted(bag), "paths differ: %s vs %s" % (sorted(ref), sorted(bag)))
    ok = True
    for name in sorted(ref):
        r, b = ref[name], bag[name]
        count_dev = abs(len(b) - len(r)) / len(r)
        # dk key image by key image when the counts agree, else the paths' mean dk.
        if len(r) == len(b):
            dk_dev = max(abs(kb["dk"] - kr["dk"]) / kr["dk"] for kr, kb in zip(r, b))
            how = "max per key image"
        else:
            mr = sum(k["dk"] for k in r) / len(r)
            mb = sum(k["dk"] for k in b) / len(b)
            dk_dev = abs(mb - mr) / mr
            how = "mean over the path"
        print("[figures] %s: key images in-process %d, from the bag %d (%.1f %%); dk deviation (%s) %.3f %%"
              % (name, len(r), len(b), 100 * count_dev, how, 100 * dk_dev))
        ok = ok and count_dev <= 0.10 and dk_dev <= 0.05
    check(ok, "a path is outside the bounds (key images within 10 %, dk within 5 %)")


def step_navigate(navigate, work):
    out = os.path.join(work, "run_bag_memory")
    p = run([navigate, "--memory", os.path.join(work, "memory_bag"), "--out", out], "default mission")
    sys.stdout.write(p.stdout)
    check(p.returncode == 0, "vmnav-navigate: " + p.stderr)
    with open(os.path.join(out, "summary.json")) as f:
        s = json.load(f)
    print("[figures] default mission on the bag-taught memory: success=%s final_position_error_m=%.4f "
          "final_heading_error_deg=%.3f max_lateral_error_m=%.4f distance_m=%.2f route_paths=%d"
          % (s["success"], s["final_position_error_m"], s["final_heading_error_deg"], s["max_lateral_error_m"],
             s["distance_m"], s["route_paths"]))
    check(s["success"], "mission failed: " + str(s.get("stop_reason")))
    check(s["final_position_error_m"] <= 0.02, "final position error above 2 cm")
    check(s["final_heading_error_deg"] <= 1.0, "final heading error above 1 deg")


def step_replay(navigate, work):
    out = os.path.join(work, "replay_P2")
    p = run([navigate, "--bag", os.path.join(work, "bags", "P2.bag")] + TOPICS +
            ["--memory", os.path.join(work, "memory_bag"), "--out", out], "vmnav-navigate --bag P2.bag")
    sys.stdout.write(p.stdout)
    check(p.returncode in (0, 1), "vmnav-navigate --bag: exit %d: %s" % (p.returncode, p.stderr))
    with open(os.path.join(out, "commands.csv")) as f:
        rows = f.read().splitlines()[1:]
    with open(os.path.join(out, "summary.json")) as f:
        s = json.load(f)
    print("[figures] replay of P2.bag: %d commands, success=%s stop_reason=%s"
          % (len(rows), s["success"], s.get("stop_reason")))
    check(len(rows) > 0, "no command written")


def step_bad(teach, navigate, work):
    bag = os.path.join(work, "bags", "P2.bag")
    missing = os.path.join(work, "no_such.bag")
    cases = [
        ("teach, missing bag", [teach, "--bag", missing] + TOPICS, missing),
        ("teach, unknown image topic", [teach, "--bag", bag, "--image-topic", "/nope", "--odom-topic", "/odom"],
         "/nope"),
        ("teach, odometry topic of images", [teach, "--bag", bag, "--image-topic", "/camera/image_raw",
                                              "--odom-topic", "/camera/image_raw"], "nav_msgs/Odometry"),
        ("teach, image topic of odometry", [teach, "--bag", bag, "--image-topic", "/odom"], "sensor_msgs/Image"),
        ("navigate, missing bag", [navigate, "--bag", missing, "--memory", os.path.join(work, "memory_bag")],
         missing),
        ("navigate, unknown odometry topic", [navigate, "--bag", bag, "--image-topic", "/camera/image_raw",
                                              "--odom-topic", "/nope", "--memory",
                                              os.path.join(work, "memory_bag")], "/nope"),
    ]
    ok = True
    for i, (what, cmd, needle) in enumerate(cases):
        out = os.path.join(work, "bad_%d" % i)
        p = run(cmd + ["--out", out], what)
        lines = p.stderr.strip().splitlines()
        good = p.returncode == 2 and len(lines) == 1 and needle in p.stderr and not os.path.exists(out)
        print("%s %s: %s" % ("ok  " if good else "FAIL", what, p.stderr.strip()))
        ok = ok and good
    check(ok, "a bad input did not exit with 2 and one line, or wrote its output")


def concatenate_bags(sources, target, gap):
    """Writes the bags `sources` one after the other into `target`, each shifted
    in time (record time and header stamps) to begin `gap` s after the previous
    one ends. Returns each source's span in the target, in s after its start."""
    import rosbag
    import rospy
    spans, t0, cursor = [], None, None
    with rosbag.Bag(target, "w") as out:
        for src in sources:
            with rosbag.Bag(src) as b:
                begin, end = b.get_start_time(), b.get_end_time()
                shift = 0.0 if cursor is None else cursor + gap - begin
                if t0 is None:
                    t0 = begin
                d = rospy.Duration.from_sec(shift)
                for topic, msg, t in b.read_messages():
                    if hasattr(msg, "header"):
                        msg.header.stamp = msg.header.stamp + d
                    out.write(topic, msg, t + d)
                spans.append((begin + shift - t0, end + shift - t0))
                cursor = end + shift
    return spans


def step_segments(teach, work):
    combined = os.path.join(work, "P1_P2.bag")
    t = time.monotonic()
    spans = concatenate_bags([os.path.join(work, "bags", n + ".bag") for n in ("P1", "P2")], combined, 3.0)
    print("[timing] concatenating P1.bag and P2.bag: %.1f s; spans in it: %s" % (time.monotonic() - t, spans))
    cut = (spans[0][1] + spans[1][0]) / 2  # in the gap
    segments = os.path.join(work, "segments.yaml")
    with open(segments, "w") as f:
        f.write("# P1.bag then P2.bag, 3 s apart\npaths:\n  - {name: P1, start: 0, end: %.3f}\n"
                "  - {name: P2, start: %.3f, end: %.3f}\n" % (cut, cut, spans[1][1] + 1.0))
    out = os.path.join(work, "memory_segments")
    p = run([teach, "--bag", combined, "--segments", segments] + TOPICS + ["--camera", "perspective", "--out", out],
            "vmnav-teach --bag P1_P2.bag --segments")
    sys.stdout.write(p.stdout)
    check(p.returncode == 0, "vmnav-teach --segments: " + p.stderr)
    ref = load_memory(os.path.join(work, "memory_bag"))
    seg = load_memory(out)
    check(sorted(seg) == ["P1", "P2"], "paths: %s" % sorted(seg))
    for name in ("P1", "P2"):
        r, g = ref[name], seg[name]
        check(len(r) == len(g), "%s: %d key images from its own bag, %d from its segment" % (name, len(r), len(g)))
        dk_dev = max(abs(kg["dk"] - kr["dk"]) / kr["dk"] for kr, kg in zip(r, g))
        print("[figures] %s: key images from its bag %d, from its segment %d; dk deviation max %.2e %%"
              % (name, len(r), len(g), 100 * dk_dev))
        check(dk_dev <= 1e-6, "%s: dk differs by %.2e" % (name, dk_dev))
    # Bad segment files: exit 2, one line naming the file and the field, nothing written.
    def bad_file(name, text):
        path = os.path.join(work, name)
        with open(path, "w") as f:
            f.write(text)
        return path
    cases = [
        ("overlapping", bad_file("overlap.yaml", "paths:\n  - {name: A, start: 0, end: 10}\n"
                                                 "  - {name: B, start: 5, end: 20}\n"), "paths[1].start"),
        ("end before start", bad_file("order.yaml", "paths:\n  - {name: A, start: 4, end: 2}\n"), "paths[0].end"),
        ("two names alike", bad_file("names.yaml", "paths:\n  - {name: A, start: 0, end: 2}\n"
                                                   "  - {name: A, start: 3, end: 5}\n"), "paths[1].name"),
        ("missing end", bad_file("missing.yaml", "paths:\n  - {name: A, start: 0}\n"), "paths[0]"),
        ("not a number", bad_file("nan.yaml", "paths:\n  - {name: A, start: zero, end: 2}\n"), "paths[0].start"),
        ("unknown field", bad_file("typo.yaml", "paths:\n  - {name: A, begin: 0, end: 2}\n"), "begin"),
        ("no image in the segment", bad_file("late.yaml", "paths:\n  - {name: A, start: 500, end: 600}\n"),
         "no image"),
        ("missing file", os.path.join(work, "no_such_segments.yaml"), "no_such_segments.yaml"),
    ]
    ok = True
    for i, (what, path, needle) in enumerate(cases):
        dest = os.path.join(work, "bad_segments_%d" % i)
        p = run([teach, "--bag", combined, "--segments", path] + TOPICS + ["--out", dest], what)
        lines = p.stderr.strip().splitlines()
        good = p.returncode == 2 and len(lines) == 1 and needle in p.stderr and not os.path.exists(dest)
        print("%s %s: %s" % ("ok  " if good else "FAIL", what, p.stderr.strip()))
        ok = ok and good
    p = run([teach, "--bag", combined, "--bag", combined, "--segments", segments] + TOPICS +
            ["--out", os.path.join(work, "bad_segments_two_bags")], "two bags")
    good = p.returncode == 2 and "one --bag" in p.stderr
    print("%s two bags: %s" % ("ok  " if good else "FAIL", p.stderr.strip()))
    ok = ok and good
    check(ok, "a bad segment file did not exit with 2 and one line, or wrote its output")
    os.remove(combined)


def main():
    step, teach, navigate, work = sys.argv[1:5]
    os.makedirs(work, exist_ok=True)
    if step == "record":
        step_record(teach, work)
    elif step == "teach":
        step_teach(teach, work)
    elif step == "navigate":
        step_navigate(navigate, work)
    elif step == "replay":
        step_replay(navigate, work)
    elif step == "bad":
        step_bad(teach, navigate, work)
    elif step == "segments":
        step_segments(teach, work)
    else:
        check(False, "unknown step " + step)
    print("PASS")


if __name__ == "__main__":
    main()
