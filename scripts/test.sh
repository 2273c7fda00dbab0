#!/usr/bin/env bash
# Runs setup (install what is missing, configure, build), then every ctest
# suite (labels unit, closed_loop, trials, package, docs, cluster when Slurm is
# installed, and ros when ROS 1 is built).
#   scripts/test.sh                 all labels
#   scripts/test.sh -L unit         any extra ctest arguments
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build_dir="${VMNAV_BUILD_DIR:-$here/build}"
"$here/scripts/setup.sh"
jobs="$(nproc 2>/dev/null || echo 2)"
cd "$build_dir"
ctest --output-on-failure -j "$jobs" "$@"
