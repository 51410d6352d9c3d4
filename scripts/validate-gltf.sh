#!/usr/bin/env bash
# Validates glTF/GLB files with the Khronos glTF-Validator (npm package
# gltf-validator, pinned in scripts/gltf-validator/package-lock.json).
#
#   scripts/validate-gltf.sh FILE.glb...
#
# Exits 1 if any file has a validation error, 2 on bad usage. Node.js is
# needed: when it is missing the script installs it with apt-get (as root on
# Debian/Ubuntu); when it cannot, it prints a loud SKIPPED message and exits
# 0, unless CENA_REQUIRE_VALIDATOR=1, when it exits 3.
set -euo pipefail

here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
tool="$here/gltf-validator"

if [ "$#" -eq 0 ]; then
  echo "usage: $0 FILE.glb|FILE.gltf..." >&2
  exit 2
fi

skip() {
  echo "==================================================================" >&2
  echo "SKIPPED glTF validation: $1" >&2
  echo "==================================================================" >&2
  if [ "${CENA_REQUIRE_VALIDATOR:-0}" = 1 ]; then exit 3; fi
  exit 0
}

if ! command -v node >/dev/null || ! command -v npm >/dev/null; then
  if command -v apt-get >/dev/null && [ "$(id -u)" = 0 ]; then
    echo "node/npm not found; installing them with apt-get" >&2
    { apt-get update -qq && DEBIAN_FRONTEND=noninteractive apt-get install -y -qq nodejs npm; } >&2 \
      || skip "apt-get could not install nodejs and npm"
  else
    skip "node and npm are not installed (and apt-get as root is not available)"
  fi
fi

if [ ! -d "$tool/node_modules/gltf-validator" ]; then
  echo "installing gltf-validator into $tool/node_modules" >&2
  (cd "$tool" && npm ci --no-audit --no-fund --silent) >&2 \
    || skip "npm ci could not install gltf-validator (no network?)"
fi

exec node "$tool/validate.mjs" "$@"
