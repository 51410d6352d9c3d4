#!/usr/bin/env bash
# The lever table for the window and the benchmark side by side
# (docs/performance.md, "The 2021 kind of scene in the window"): for one
# scene, every lever on and then each one off, ROUNDS rounds of `cena view
# --no-vsync --report-fps` (the default present path) and `cena bench` at
# the window's size, alternated within a round. Prints a markdown table of
# frames per second, median (min – max), and the window's median as a
# fraction of the benchmark's.
#   bench/window-levers.sh [ROUNDS] [SCENE.xml] [TIME]
# Needs a display (DISPLAY set; under Xvfb the screen must be 24-bit).
# CENA=binary picks the build; FRAMES=N frames a window run (default 240,
# half that in the benchmark).
set -euo pipefail
rounds="${1:-3}"
root="$(cd "$(dirname "$0")/.." && pwd)"
scene="${2:-$root/scenes/bench/solar-2021-kind.xml}"
time="${3:-30}"
# shellcheck source=bench/window-common.sh
. "$root/bench/window-common.sh"
frames="${FRAMES:-240}"
read -r w h < <(size "$scene" || true)
w="${w:-800}"; h="${h:-600}"
levers=("" --no-lod --no-impostors --no-far-lighting --no-instancing --no-frustum-culling
        --no-backface-culling --no-sort "--msaa 4")
echo "$(basename "$scene") at ${w}×${h}, t = $time, $rounds rounds"
echo
echo "| levers | window (\`cena view\`) | \`cena bench\` | window ÷ bench |"
echo "|---|---:|---:|---:|"
for l in "${levers[@]}"; do
  view=(); bench=()
  for _ in $(seq "$rounds"); do
    # shellcheck disable=SC2086
    view+=("$("$cena" view "$scene" --no-vsync --report-fps --frames "$frames" --time "$time" \
      $l 2>/dev/null | fps)")
    # shellcheck disable=SC2086
    bench+=("$("$cena" bench "$scene" --frames $((frames / 2)) --time "$time" --width "$w" \
      --height "$h" $l 2>/dev/null | fps)")
  done
  echo "| ${l:-all on} | $(stats "${view[@]}") | $(stats "${bench[@]}") | $(ratio "${view[@]}" "${bench[@]}") |"
done
