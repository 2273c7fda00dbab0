#!/usr/bin/env bash
# Main job: setup + build, then teach and navigate on the default world.
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
"$here/scripts/setup.sh"
echo "demo: the teach/navigate apps are not built yet; the library and its tests are." >&2
