#!/usr/bin/env bash
# The window against the benchmark (docs/performance.md, "The window's
# present path"): for each scene, ROUNDS rounds of `cena view` through each
# present path and `cena bench` at the window's size, alternated within a
# round so drift hits every column alike. Prints a markdown table of frames
# per second: median (min – max) over the rounds, and the window's median
# as a fraction of the benchmark's.
#   bench/window.sh [ROUNDS] [SCENE.xml ...]
# Needs a display (DISPLAY set; under Xvfb the screen must be 24-bit).
# CENA=binary picks the build (default: target/release/cena, built if
# missing); FRAMES=N frames a run (default 300 in the window, half that in
# the benchmark).
set -euo pipefail
rounds="${1:-5}"
shift || true
root="$(cd "$(dirname "$0")/.." && pwd)"
# shellcheck source=bench/window-common.sh
. "$root/bench/window-common.sh"
frames="${FRAMES:-300}"
scenes=("$@")
[ ${#scenes[@]} -gt 0 ] || scenes=("$root/scenes/bench/grid-64-animated.xml"
  "$root/scenes/bench/grid-64-animated-2021.xml" "$root/scenes/bench/solar-2021-kind.xml"
  "$root/scenes/bench/solar-2021-kind-world.xml")
echo "| scene | size | window, shared memory | window, surface | \`cena bench\` | shared ÷ bench | surface ÷ bench |"
echo "|---|---|---:|---:|---:|---:|---:|"
for scene in "${scenes[@]}"; do
  read -r w h < <(size "$scene" || true)
  w="${w:-800}"; h="${h:-600}"
  time=0
  case "$scene" in *solar*) time=30 ;; esac
  shared=(); surface=(); bench=()
  for _ in $(seq "$rounds"); do
    shared+=("$("$cena" view "$scene" --no-vsync --report-fps --frames "$frames" --time "$time" \
      --present shared-memory 2>/dev/null | fps)")
    surface+=("$("$cena" view "$scene" --no-vsync --report-fps --frames "$frames" --time "$time" \
      --present surface 2>/dev/null | fps)")
    bench+=("$("$cena" bench "$scene" --frames $((frames / 2)) --time "$time" --width "$w" \
      --height "$h" 2>/dev/null | fps)")
  done
  echo "| $(basename "$scene") | ${w}×${h} | $(stats "${shared[@]}") | $(stats "${surface[@]}") |" \
    "$(stats "${bench[@]}") | $(ratio "${shared[@]}" "${bench[@]}") |" \
    "$(ratio "${surface[@]}" "${bench[@]}") |"
done
