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
tool="$here/threejs-check"
root="$(cd "$here/.." && pwd)"

if [ "$#" -lt 1 ] || [ "$#" -gt 2 ]; then
  echo "usage: $0 SCENE.xml [EXPORTED.glb]" >&2
  exit 2
fi
scene="$1"

skip() {
  echo "==================================================================" >&2
  echo "SKIPPED three.js load check: $1" >&2
  echo "==================================================================" >&2
  if [ "${CENA_REQUIRE_VALIDATOR:-0}" = 1 ]; then exit 3; fi
  exit 0
}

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

if ! command -v node >/dev/null || ! command -v npm >/dev/null; then
  if command -v apt-get >/dev/null && [ "$(id -u)" = 0 ]; then
    echo "node/npm not found; installing them with apt-get" >&2
    { apt-get update -qq && DEBIAN_FRONTEND=noninteractive apt-get install -y -qq nodejs npm; } >&2 \
      || skip "apt-get could not install nodejs and npm"
  else
    skip "node and npm are not installed (and apt-get as root is not available)"
  fi
fi

if [ ! -d "$tool/node_modules/three" ]; then
  echo "installing three into $tool/node_modules" >&2
  (cd "$tool" && npm ci --no-audit --no-fund --silent) >&2 \
    || skip "npm ci could not install three (no network?)"
fi

node "$tool/check.mjs" "$glb" "$out/t0.json" "$out/t5.json"
