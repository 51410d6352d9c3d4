#!/usr/bin/env bash
# The CENA_REQUIRE_* variables, proven on the real test binaries: each one
# is run in an environment that lacks its resource, once with the variable
# set (it must fail, naming the variable) and once without (it must pass,
# saying it skipped).
#
#   GPU      render_cli (cena) and analytic (cena-render), with WGPU_BACKEND=dx12
#            (no such backend off Windows) and, for Vulkan, VK_ICD_FILENAMES=/nonexistent
#   display  viewer_window, with DISPLAY unset and a PATH holding no Xvfb
#   course   course_files (cena-scene), with CENA_SHARED=/nonexistent
#
# Usage: scripts/check-require.sh   (from anywhere; builds the test binaries first)
# crates/cena/tests/require.rs checks the same on every `cargo test`, with probes.
set -euo pipefail
cd "$(dirname "$0")/.."

# The test binary of `cargo test -p PKG --test NAME`, built.
binary() {
  cargo test -p "$1" --test "$2" --no-run --message-format=json 2>/dev/null |
    python3 -c '
import json, sys
for line in sys.stdin:
    m = json.loads(line)
    if m.get("reason") == "compiler-artifact" and m["target"]["name"] == sys.argv[1] \
            and "test" in m["target"]["kind"] and m.get("executable"):
        print(m["executable"])' "$2"
}

fail=0
# expect NAME VAR BIN ENV...: BIN with ENV fails under VAR=1 naming VAR,
# and passes with a skipping line without it.
expect() {
  local name=$1 var=$2 bin=$3
  shift 3
  local out
  out="$(env -u CENA_REQUIRE_GPU -u CENA_REQUIRE_DISPLAY -u CENA_REQUIRE_COURSE \
    "$@" "$var=1" "$bin" --test-threads=1 2>&1)" && {
    echo "FAIL  $name: passed with $var=1"
    fail=1
    return
  }
  if ! grep -q "$var is set, so this test fails instead of skipping" <<<"$out"; then
    echo "FAIL  $name: failed with $var=1, but not naming $var:"
    tail -20 <<<"$out"
    fail=1
    return
  fi
  out="$(env -u CENA_REQUIRE_GPU -u CENA_REQUIRE_DISPLAY -u CENA_REQUIRE_COURSE \
    "$@" "$bin" --test-threads=1 --nocapture 2>&1)" || {
    echo "FAIL  $name: failed without $var:"
    tail -20 <<<"$out"
    fail=1
    return
  }
  if ! grep -q "skipping: .*(set $var=1 to fail instead)" <<<"$out"; then
    echo "FAIL  $name: passed without $var but said no 'skipping:' line"
    fail=1
    return
  fi
  echo "ok    $name: fails with $var=1, skips without ($(grep -c "skipping:" <<<"$out") skipping lines)"
}

render_cli="$(binary cena render_cli)"
analytic="$(binary cena-render analytic)"
viewer_window="$(binary cena viewer_window)"
course_files="$(binary cena-scene course_files)"
empty="$(mktemp -d)"
trap 'rm -rf "$empty"' EXIT

expect "render_cli, no backend" CENA_REQUIRE_GPU "$render_cli" WGPU_BACKEND=dx12
expect "analytic, no Vulkan driver" CENA_REQUIRE_GPU "$analytic" \
  WGPU_BACKEND=vulkan VK_ICD_FILENAMES=/nonexistent VK_DRIVER_FILES=/nonexistent
expect "viewer_window, no display" CENA_REQUIRE_DISPLAY "$viewer_window" \
  -u DISPLAY -u WAYLAND_DISPLAY PATH="$empty"
expect "course_files, no course" CENA_REQUIRE_COURSE "$course_files" CENA_SHARED=/nonexistent

exit $fail
