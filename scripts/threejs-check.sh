#!/usr/bin/env bash
# Loads a scene exported by `cena export` with three.js's GLTFLoader in Node
# (npm package three, pinned in scripts/threejs-check/package-lock.json) and
# checks its nodes, meshes, materials, lights, camera and animations, and
# every mesh's world position at t = 0 and t = 5 with the animations played,
# against what `cena inspect` says of the scene.
#
#   scripts/threejs-check.sh SCENE.xml [EXPORTED.glb]
#
# Without EXPORTED.glb the scene is exported first. Uses the binaries in
# $CENA_BIN (default target/release), building them if missing.
#
# Exits 1 if three.js disagrees with cena, 2 on bad usage. Node.js is
# needed: when it is missing the script installs it with apt-get (as root on
# Debian/Ubuntu); when it cannot, it prints a loud SKIPPED message and exits
# 0, unless CENA_REQUIRE_VALIDATOR=1, when it exits 3.
set -euo pipefail

here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
SKIP_WHAT="three.js load check"
# shellcheck source=scripts/node-tools.sh
. "$here/node-tools.sh"
tool="$here/threejs-check"
root="$(cd "$here/.." && pwd)"

if [ "$#" -lt 1 ] || [ "$#" -gt 2 ]; then
  echo "usage: $0 SCENE.xml [EXPORTED.glb]" >&2
  exit 2
fi
scene="$1"


bin="${CENA_BIN:-$root/target/release}"
if [ ! -x "$bin/cena" ]; then
  (cd "$root" && cargo build --release -p cena --bin cena)
fi
out="$(mktemp -d)"
trap 'rm -rf "$out"' EXIT
glb="${2:-$out/scene.glb}"
if [ "$#" -eq 1 ]; then
  "$bin/cena" export "$scene" -o "$glb"
fi
"$bin/cena" inspect "$scene" --json --time 0 > "$out/t0.json"
"$bin/cena" inspect "$scene" --json --time 5 > "$out/t5.json"

need_node

need_package "$tool" three

node "$tool/check.mjs" "$glb" "$out/t0.json" "$out/t5.json"
