#!/usr/bin/env bash
# Main job: install what is missing and build (scripts/setup.sh), then teach the
# default world's paths and navigate the default mission in the simulator.
#   scripts/demo.sh                       perspective camera
#   VMNAV_CAMERA=catadioptric scripts/demo.sh
# Outputs go to ./out/ (memory, ground truth, run with plots).
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build_dir="${VMNAV_BUILD_DIR:-$here/build}"
camera="${VMNAV_CAMERA:-perspective}"
"$here/scripts/setup.sh"
export VMNAV_DATA_DIR="$here/share"
out="${VMNAV_OUT:-out}"
mkdir -p "$out"
echo "== teach: driving the default paths with the $camera camera" >&2
"$build_dir/apps/teach/vmnav-teach" --camera "$camera" --out "$out/memory"
echo "== navigate: the default mission" >&2
set +e
"$build_dir/apps/navigate/vmnav-navigate" --memory "$out/memory" --out "$out/run"
rc=$?
set -e
echo "== summary ($out/run/summary.json)"
cat "$out/run/summary.json"
echo
echo "pictures: $out/run/trajectory.png $out/run/errors.png $out/memory_groundtruth/topview.png $out/memory_graph.png"
exit $rc
