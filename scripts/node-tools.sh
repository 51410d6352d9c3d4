# Shared by validate-gltf.sh and threejs-check.sh (sourced, not run): the
# SKIPPED policy and getting Node.js and a pinned npm package in place.
# The sourcing script sets SKIP_WHAT (what is skipped, for the message).

# Prints a loud SKIPPED message and exits 0, or 3 with CENA_REQUIRE_VALIDATOR=1.
skip() {
  echo "==================================================================" >&2
  echo "SKIPPED $SKIP_WHAT: $1" >&2
  echo "==================================================================" >&2
  if [ "${CENA_REQUIRE_VALIDATOR:-0}" = 1 ]; then exit 3; fi
  exit 0
}

# Node.js and npm, installed with apt-get (as root on Debian/Ubuntu) when missing.
need_node() {
  if ! command -v node >/dev/null || ! command -v npm >/dev/null; then
    if command -v apt-get >/dev/null && [ "$(id -u)" = 0 ]; then
      echo "node/npm not found; installing them with apt-get" >&2
      { apt-get update -qq && DEBIAN_FRONTEND=noninteractive apt-get install -y -qq nodejs npm; } >&2 \
        || skip "apt-get could not install nodejs and npm"
    else
      skip "node and npm are not installed (and apt-get as root is not available)"
    fi
  fi
}

# need_package DIR NAME: the package pinned in DIR/package-lock.json, installed once.
need_package() {
  if [ ! -d "$1/node_modules/$2" ]; then
    echo "installing $2 into $1/node_modules" >&2
    (cd "$1" && npm ci --no-audit --no-fund --silent) >&2 \
      || skip "npm ci could not install $2 (no network?)"
  fi
}
