#!/usr/bin/env bash
# Validates glTF/GLB files with the Khronos glTF-Validator (npm package
# gltf-validator, pinned in scripts/gltf-validator/package-lock.json).
#
#   scripts/validate-gltf.sh FILE.glb...
#   scripts/validate-gltf.sh --cena-outputs
#
# --cena-outputs validates what cena itself writes: scenes/solar-system.xml
# through `cena export`, and every generator primitive as .glb. It uses the
# binaries in $CENA_BIN (default target/release), building them if missing.
# It then loads the exported solar system with three.js
# (scripts/threejs-check.sh) and checks it against cena.
#
# Exits 1 if any file has a validation error, 2 on bad usage. Node.js is
# needed: when it is missing the script installs it with apt-get (as root on
# Debian/Ubuntu); when it cannot, it prints a loud SKIPPED message and exits
# 0, unless CENA_REQUIRE_VALIDATOR=1, when it exits 3.
set -euo pipefail

here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
SKIP_WHAT="glTF validation"
# shellcheck source=scripts/node-tools.sh
. "$here/node-tools.sh"
tool="$here/gltf-validator"

if [ "$#" -eq 0 ]; then
  echo "usage: $0 FILE.glb|FILE.gltf..." >&2
  exit 2
fi


cena_outputs=0
if [ "$1" = "--cena-outputs" ]; then
  cena_outputs=1
  root="$(cd "$here/.." && pwd)"
  bin="${CENA_BIN:-$root/target/release}"
  if [ ! -x "$bin/cena" ] || [ ! -x "$bin/generator" ]; then
    (cd "$root" && cargo build --release -p cena --bin cena --bin generator)
  fi
  out="$(mktemp -d)"
  trap 'rm -rf "$out"' EXIT
  "$bin/cena" export "$root/scenes/solar-system.xml" -o "$out/solar-system.glb"
  # A one-patch file, so the patch primitive needs no course files.
  {
    echo 1
    echo "0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15"
    echo 16
    for z in 0 1 2 3; do for x in 0 1 2 3; do
      y=0; if [ "$x" -gt 0 ] && [ "$x" -lt 3 ] && [ "$z" -gt 0 ] && [ "$z" -lt 3 ]; then y=2; fi
      echo "$x, $y, $z"
    done; done
  } > "$out/bump.patch"
  n=0
  while read -r name args; do
    n=$((n + 1))
    # shellcheck disable=SC2086
    "$bin/generator" $name $args "$out/$n-$name.glb"
  done <<LIST
plane 2 3
box 2 3
box 1 2 3 2
sphere 1 10 10
cone 1 2 10 4
cylinder 1 2 12 3
torus 1 0.3 16 8
ring 0.5 1 12
patch $out/bump.patch 8
LIST
  set -- "$out"/*.glb
fi

need_node

need_package "$tool" gltf-validator

status=0
node "$tool/validate.mjs" "$@" || status=$?
if [ "$cena_outputs" = 1 ]; then
  three=0
  CENA_BIN="$bin" "$here/threejs-check.sh" "$root/scenes/solar-system.xml" "$out/solar-system.glb" \
    || three=$?
  if [ "$status" = 0 ]; then status=$three; fi
fi
exit "$status"
