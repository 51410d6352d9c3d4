#!/usr/bin/env bash
# Builds the browser version of cena (issue 19) into
# web/dist/, a static folder any static host serves:
#   index.html, pkg/cena_web.js + pkg/cena_web_bg.wasm, and the demo
#   (scenes/solar-system.xml with the models and textures it names).
# Installs what it needs: the wasm32 target, and wasm-bindgen-cli at the
# version web/Cargo.lock pins; runs wasm-opt -Oz when a binaryen newer than
# Debian 12's (108, which breaks the module) is installed. Prints the gzipped
# .wasm size and fails above 6 MB (issue 19).
# CI runs it (.ci/run, with CARGO_TARGET_DIR in a temporary folder it
# removes afterwards); the page is then tested by crates/cena/tests/browser.rs
# (after npm ci in web/tests). The target folder defaults to web/target.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
web=$root/web
dist=$web/dist
export CARGO_TARGET_DIR=${CARGO_TARGET_DIR:-$web/target}
target=wasm32-unknown-unknown
limit=$((6 * 1000 * 1000))

if ! rustup target list --installed | grep -qx "$target"; then
  rustup target add "$target"
fi

# The CLI must be the exact version of the wasm-bindgen crate in the lock.
wb=$(awk '/^name = "wasm-bindgen"$/ { getline; gsub(/version = |"/, ""); print; exit }' "$web/Cargo.lock")
if ! command -v wasm-bindgen >/dev/null || [ "$(wasm-bindgen --version)" != "wasm-bindgen $wb" ]; then
  echo "installing wasm-bindgen-cli $wb"
  # --locked first; a registry that lacks one of the CLI's locked crates
  # (this machine's lacks webpki-roots 1.0.11) gets the same CLI unlocked.
  cargo install wasm-bindgen-cli --version "$wb" --locked \
    || cargo install wasm-bindgen-cli --version "$wb"
fi

(cd "$web" && nice -n 10 cargo build --target "$target" --profile web -p cena-web)
wasm=$CARGO_TARGET_DIR/$target/web/cena_web.wasm

rm -rf "$dist"
mkdir -p "$dist/pkg"
wasm-bindgen --target web --no-typescript --out-dir "$dist/pkg" "$wasm"
out=$dist/pkg/cena_web_bg.wasm
# wasm-opt -Oz when binaryen is newer than Debian 12's 108: measured here,
# 108 breaks wasm-bindgen 0.2.130's output whatever the flags (with the
# --enable-* list the page fails with "WebAssembly.Table.set(): Argument 1
# is invalid for table"; with --all-features "invalid value type 0x0").
binaryen=$(wasm-opt --version 2>/dev/null | grep -o '[0-9]\+' | head -1 || true)
if [ -z "$binaryen" ]; then
  echo "wasm-opt not found (apt-get install binaryen): the module is not optimised" >&2
elif [ "$binaryen" -le 108 ]; then
  echo "wasm-opt $binaryen breaks wasm-bindgen's output: the module is not optimised" >&2
elif wasm-opt -Oz --enable-bulk-memory --enable-nontrapping-float-to-int \
  --enable-sign-ext --enable-mutable-globals --enable-multivalue --enable-reference-types \
  -o "$out.opt" "$out"; then
  mv "$out.opt" "$out"
else
  rm -f "$out.opt"
  echo "wasm-opt failed: keeping the unoptimised module" >&2
fi

cp "$web/page/index.html" "$dist/"
# The demo and exactly the files it names.
mkdir -p "$dist/scenes"
cp "$root/scenes/solar-system.xml" "$dist/scenes/"
grep -o 'file="[^"]*"' "$root/scenes/solar-system.xml" | sed 's/^file="//; s/"$//' | sort -u |
  while read -r f; do
    mkdir -p "$dist/scenes/$(dirname "$f")"
    cp "$root/scenes/$f" "$dist/scenes/$f"
  done

raw=$(wc -c <"$out")
gz=$(gzip -9 -c "$out" | wc -c)
printf 'web/dist/pkg/cena_web_bg.wasm: %d bytes, %d gzipped (-9)\n' "$raw" "$gz"
if [ "$gz" -gt "$limit" ]; then
  echo "the gzipped .wasm is over the 6 MB limit of issue 19" >&2
  exit 1
fi
