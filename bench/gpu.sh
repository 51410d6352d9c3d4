#!/usr/bin/env bash
# Runs `cena bench` on a machine with a real GPU and prints a markdown table:
# 100,000 and 1,000,000 instances, 256 lights, the solar system at 4K.
# Usage: bench/gpu.sh [FRAMES]   (default 30; a few minutes in all)
set -euo pipefail
frames="${1:-30}"
root="$(cd "$(dirname "$0")/.." && pwd)"
cena="$root/target/release/cena"
[ -x "$cena" ] || cargo build --release -p cena --manifest-path "$root/Cargo.toml"
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
python3 "$root/crates/cena-render/benches/make_scenes.py" "$work" >/dev/null
"$cena" generate sphere 1 32 32 "$work/sphere_1_32_32.3d" >/dev/null
run() { # name, scene, extra args...
  local name="$1" scene="$2"; shift 2
  local out
  if ! out="$("$cena" bench "$scene" --frames "$frames" --warmup 3 "$@" 2>&1)"; then
    echo "| $name | failed: $(echo "$out" | tail -1) | | | | | |"; return
  fi
  local fps tris med cpu gpu
  fps="$(echo "$out" | grep -E '^[0-9.]+ fps$' | cut -d' ' -f1)"
  tris="$(echo "$out" | sed -n 's/.*triangles: \([0-9]*\) drawn.*/\1/p')"
  med="$(echo "$out" | sed -n 's/^frame (render + readback): median \([0-9.]*\) ms.*/\1/p')"
  cpu="$(echo "$out" | sed -n 's/^cpu per frame: \([0-9.]*\) ms.*/\1/p')"
  gpu="$(echo "$out" | sed -n 's/^gpu per frame: median \([0-9.]*\) ms.*/\1/p')"
  echo "| $name | $(echo "$out" | sed -n 's/^scene: [^(]*(\(.*\))$/\1/p') | $tris | $med | ${cpu:--} | ${gpu:--} | $fps |"
}
echo "| scene | adapter | triangles | median ms | CPU ms | GPU ms | fps |"
echo "|---|---|---:|---:|---:|---:|---:|"
run "100,000 instances" "$work/instances_100000.xml"
[ -f "$work/instances_1000000.xml" ] && run "1,000,000 instances" "$work/instances_1000000.xml"
run "256 lights" "$work/lights_256.xml"
run "solar system 4K" "$root/scenes/solar-system.xml" --width 3840 --height 2160
