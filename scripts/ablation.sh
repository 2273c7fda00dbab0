#!/usr/bin/env bash
# The ablation of docs/ablation.md: randomized trials (vmnav-trials) of the
# paper's method, vmnav's, vmnav with each addition removed in turn and the
# paper's with each addition added in turn; one summary.json per row, then the
# table (docs/ablation_table.md-style markdown on stdout and in OUT/table.md).
#
#   scripts/ablation.sh MEMORY OUT [TRIALS] [SEED] [ROWS]
#     MEMORY  a memory taught on the default world (its _groundtruth beside it)
#     OUT     output directory (one sub-directory per row, kept between runs:
#             a row whose summary.json exists is not run again)
#     TRIALS  trials per row (default 20), SEED the base seed (default 2)
#     ROWS    rows to run, space-separated (default: all), e.g. "paper vmnav vmnav-gates"
#   VMNAV_BUILD_DIR (default build/), VMNAV_JOBS (default nproc), VMNAV_SENSOR
#   (default ideal, the sensor of the table in docs/ablation.md; realistic: the
#   sensor model of docs/design.md §7.1)
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="${VMNAV_BUILD_DIR:-$here/build}"
trials_bin="$build/apps/trials/vmnav-trials"
memory="${1:?usage: scripts/ablation.sh MEMORY OUT [TRIALS] [SEED] [ROWS]}"
out="${2:?usage: scripts/ablation.sh MEMORY OUT [TRIALS] [SEED] [ROWS]}"
trials="${3:-20}"
seed="${4:-2}"
jobs="${VMNAV_JOBS:-$(nproc 2>/dev/null || echo 2)}"
sensor="${VMNAV_SENSOR:-ideal}"
additions="taught_arc longitudinal_switch floor planes gates dead_reckoning progress_check goal_checks in_place_turn goal_profile blocked route_start skip_target regain_view start_heading epipolar epipolar_alone"
rows="${5:-}"
if [ -z "$rows" ]; then
  rows="paper vmnav"
  for a in $additions; do rows="$rows vmnav-$a"; done
  for a in $additions; do rows="$rows paper+$a"; done
fi
mkdir -p "$out"
for row in $rows; do
  dir="$out/$row"
  [ -f "$dir/summary.json" ] && continue
  case "$row" in
    paper) args=(--method paper) ;;
    vmnav) args=(--method vmnav) ;;
    vmnav-*) args=(--method vmnav --without "${row#vmnav-}") ;;
    paper+*) args=(--method paper --with "${row#paper+}") ;;
    *) echo "ablation: unknown row '$row'" >&2; exit 2 ;;
  esac
  echo "ablation: $row (${args[*]}), $trials trials, seed $seed" >&2
  rm -rf "$dir.partial" "$dir"
  "$trials_bin" --memory "$memory" --trials "$trials" --seed "$seed" --jobs "$jobs" --sensor "$sensor" "${args[@]}" \
    --out "$dir" > "$out/$row.log" 2>&1 || echo "ablation: $row exited with $?" >&2
done
python3 - "$out" $rows <<'PY'
import csv, json, os, sys
out, rows = sys.argv[1], sys.argv[2:]
lines = ["| row | within 3 cm, 1.5° | within 5 cm, 3° (the paper's figures) | final position p50 / p90 (cm) | "
         "heading p50 / p90 (deg) | relocalizations | failures |",
         "| --- | --- | --- | --- | --- | --- | --- |"]
for row in rows:
    p = os.path.join(out, row, "summary.json")
    if not os.path.exists(p):
        lines.append(f"| `{row}` | not run | | | | | |")
        continue
    s = json.load(open(p))
    trials = list(csv.DictReader(open(os.path.join(out, row, "trials.csv"))))
    paper = sum(1 for t in trials if t["navigator_reached"] == "1" and float(t["final_position_error_m"]) <= 0.05
                and float(t["final_heading_error_deg"]) <= 3.0)
    reloc = sum(int(t.get("relocalizations", "0") or 0) for t in trials)
    pe, he = s["final_position_error_m"], s["final_heading_error_deg"]
    fails = ", ".join(f"{k} {v}" for k, v in sorted(s.get("failure_reasons", {}).items())) or "-"
    lines.append(f"| `{row}` | {s['successes']}/{s['trials']} | {paper}/{len(trials)} | "
                 f"{pe['p50']*100:.2f} / {pe['p90']*100:.2f} | {he['p50']:.2f} / {he['p90']:.2f} | {reloc} | {fails} |")
text = "\n".join(lines) + "\n"
open(os.path.join(out, "table.md"), "w").write(text)
print(text, end="")
PY
