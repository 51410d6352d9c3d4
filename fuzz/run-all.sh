#!/usr/bin/env bash
# Runs every fuzz target for SECS seconds (default 600), one after another,
# on a scratch copy of its corpus (the repository keeps only the seeds and
# the minimised corpus written back at the end), and prints one summary
# line per target: executions, final corpus size, and any finding.
#
#   fuzz/run-all.sh [SECS] [TARGET...]
#
# Needs `cargo install cargo-fuzz` and a nightly toolchain.
set -euo pipefail
here="$(cd "$(dirname "$0")" && pwd)"
root="$(dirname "$here")"
secs="${1:-600}"
shift || true
targets=("$@")
if [ ${#targets[@]} -eq 0 ]; then
  targets=(model_3d model_obj model_ply model_glb patch texture scene_xml)
fi
work="${FUZZ_WORK:-/tmp/cena-fuzz}"
mkdir -p "$work"
cd "$here"

seed() { # target -> extra seed files from our own test inputs
  case "$1" in
    model_3d) ls "$root"/tests/bad/*.3d "$root"/tests/bad/ok/*.3d "$root"/scenes/models/{box,plane,sphere-8}.3d "$root"/scenes/tests/2021/*.3d 2>/dev/null ;;
    model_obj) ls "$root"/tests/bad/*.obj "$root"/tests/bad/ok/*.obj 2>/dev/null ;;
    model_ply) ls "$root"/tests/bad/*.ply 2>/dev/null ;;
    model_glb) ls "$root"/tests/bad/*.glb 2>/dev/null ;;
    patch) ls "$root"/tests/bad/*.patch 2>/dev/null ;;
    texture) ls "$root"/tests/bad/*.png "$root"/tests/bad/*.jpg 2>/dev/null ;;
    scene_xml) ls "$root"/tests/bad/*.xml 2>/dev/null ;;
  esac
}

for t in "${targets[@]}"; do
  len=4096
  [ "$t" = texture ] && len=16384
  c="$work/corpus-$t"
  rm -rf "$c" && mkdir -p "$c" "corpus/$t"
  cp corpus/"$t"/* "$c"/ 2>/dev/null || true
  for f in $(seed "$t"); do cp "$f" "$c/seed-$(basename "$f")"; done
  log="$work/$t.log"
  start=$(date +%s)
  set +e
  cargo +nightly fuzz run -O "$t" "$c" -- -max_total_time="$secs" \
    -max_len="$len" -timeout=10 -rss_limit_mb=2048 >"$log" 2>&1
  rc=$?
  set -e
  end=$(date +%s)
  execs=$(grep -oE '#[0-9]+' "$log" | tail -1 | tr -d '#')
  corp=$(grep -oE 'corp: [0-9]+/[0-9]+[A-Za-z]*' "$log" | tail -1)
  found=$(ls artifacts/"$t" 2>/dev/null | wc -l)
  echo "$t: $((end - start)) s, exit $rc, ${execs:-?} executions, $corp, artifacts now: $found" | tee -a "$work/summary.txt"
done
