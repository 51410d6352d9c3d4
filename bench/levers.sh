#!/usr/bin/env bash
# The lever table of docs/performance.md: `cena bench` at 1366x768 on every
# benchmark scene with all levers on, then each one off, one run each.
# Prints a markdown table of frames per second (median frame time in
# brackets). Run on an idle machine: about five minutes on 2 cores.
#   bench/levers.sh [FRAMES]     (default 12; 3 for the 100,000 asteroids)
set -euo pipefail
frames="${1:-12}"
root="$(cd "$(dirname "$0")/.." && pwd)"
cena="${CENA:-$root/target/release/cena}"
[ -x "$cena" ] || cargo build --release -p cena --manifest-path "$root/Cargo.toml"
# CENA_ROWS=NAME,NAME… runs only the rows whose scene file name (without
# .xml) is listed, e.g. CENA_ROWS=solar-2021-kind,grid-64-animated-2021.
only="${CENA_ROWS:-}"
levers=("" --no-lod --no-impostors --no-far-lighting --no-instancing --no-frustum-culling
        --no-backface-culling --no-sort "--msaa 4")
cell() { # scene, frames, time, lever
  local out
  # shellcheck disable=SC2086
  if ! out="$("$cena" bench "$1" --width 1366 --height 768 --frames "$2" --warmup 2 \
      --time "$3" $4 2>&1)"; then
    echo "failed"; return
  fi
  local fps med
  fps="$(echo "$out" | grep -E '^[0-9.]+ fps$' | cut -d' ' -f1)"
  med="$(echo "$out" | sed -n 's/^frame (render + readback): median \([0-9.]*\) ms.*/\1/p')"
  echo "$fps ($med ms)"
}
row() { # label, scene, frames, time
  if [ -n "$only" ] && [[ ",$only," != *",$(basename "$2" .xml),"* ]]; then return; fi
  local line="| $1 |"
  for l in "${levers[@]}"; do line="$line $(cell "$2" "$3" "$4" "$l") |"; done
  echo "$line"
}
head="| scene | all levers on |"
sep="|---|---:|"
for l in "${levers[@]:1}"; do head="$head \`$l\` |"; sep="$sep---:|"; done
echo "$head"; echo "$sep"
b="$root/scenes/bench"
row "1,024 static \`sphere 1 20 20\`" "$b/grid-32-static.xml" "$frames" 0
row "1,024 animated \`sphere 1 20 20\`" "$b/grid-32-animated.xml" "$frames" 0
row "4,096 static \`sphere 1 8 8\`" "$b/grid-64-static.xml" "$frames" 0
row "4,096 animated \`sphere 1 8 8\`" "$b/grid-64-animated.xml" "$frames" 0
row "4,096 animated, 2021 dialect" "$b/grid-64-animated-2021.xml" "$frames" 0
row "solar system (t = 30)" "$root/scenes/solar-system.xml" "$frames" 30
row "solar system, 2021 dialect (t = 30)" "$root/scenes/solar-system-2021.xml" "$frames" 30
row "2021 kind: box sky 6 × 4096×256, \`<scene>\` (t = 30)" "$b/solar-2021-kind.xml" "$frames" 30
row "2021 kind, \`<world>\` (t = 30)" "$b/solar-2021-kind-world.xml" "$frames" 30
row "100,000 asteroids (t = 5)" "$root/scenes/instancing-100k.xml" 3 5
