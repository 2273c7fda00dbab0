#!/usr/bin/env python3
"""Compares two vmnav-trials outputs field by field, timings and resources
aside: trials.csv up to (not including) mean_frame_ms, and summary.json without
wall_time_s, jobs and frame_ms (the frame count must agree). Exit 1 on a
difference, naming it."""
import csv
import json
import sys

a, b = sys.argv[1], sys.argv[2]


def rows(d):
    with open(d + "/trials.csv", newline="") as f:
        r = list(csv.reader(f))
    cut = r[0].index("mean_frame_ms")
    return r[0], [row[:cut] for row in r[1:]]


def summary(d):
    with open(d + "/summary.json") as f:
        j = json.load(f)
    frames = j["frame_ms"]["count"]
    for k in ("wall_time_s", "jobs", "frame_ms"):
        j.pop(k, None)
    return j, frames


ha, ra = rows(a)
hb, rb = rows(b)
bad = []
if ha != hb:
    bad.append("trials.csv headers differ")
if len(ra) != len(rb):
    bad.append("trials.csv: %d rows against %d" % (len(ra), len(rb)))
for i, (x, y) in enumerate(zip(ra, rb)):
    for name, u, v in zip(ha, x, y):
        if u != v:
            bad.append("trials.csv row %d, %s: %s against %s" % (i, name, u, v))
sa, fa = summary(a)
sb, fb = summary(b)
for k in sorted(set(sa) | set(sb)):
    if sa.get(k) != sb.get(k):
        bad.append("summary.json %s: %r against %r" % (k, sa.get(k), sb.get(k)))
if fa != fb:
    bad.append("summary.json frame_ms.count: %d against %d" % (fa, fb))
for line in bad:
    print("DIFFERENT: " + line)
print("[figures] %d trials, %d summary fields and %d frames compared: %s"
      % (len(ra), len(sa), fa, "identical" if not bad else "%d differences" % len(bad)))
sys.exit(1 if bad else 0)
