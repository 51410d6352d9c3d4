#!/usr/bin/env bash
# Regenerates every README and gallery image with `cena render` from the
# committed scenes:
#
#   scripts/make-images.sh            # builds cena (release) first
#   CENA=path/to/cena scripts/make-images.sh
#
# The README image is exactly
#   cena render scenes/solar-system.xml --time 30 -o docs/images/solar-system.png
# Gallery close-ups of the solar system take their camera from
# scripts/solar_where.py, which follows the planets along their orbits.
set -euo pipefail

root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$root"
if [[ -z "${CENA:-}" ]]; then
    cargo build --quiet --release -p cena --bin cena
    CENA="$root/target/release/cena"
fi
mkdir -p docs/images/gallery

render() {
    local out="$1"
    shift
    "$CENA" render "$@" -o "$out"
    echo "wrote $out"
}

where() { python3 scripts/solar_where.py "$@"; }

render docs/images/solar-system.png scenes/solar-system.xml --time 30

g=docs/images/gallery
small=(--width 640 --height 360 --msaa 4)
render $g/solar-system-2021.png scenes/solar-system-2021.xml --time 30 "${small[@]}"
# shellcheck disable=SC2046 # the camera flags are meant to split into words
render $g/earth.png scenes/solar-system.xml --time 30 "${small[@]}" $(where Earth 30)
# shellcheck disable=SC2046
render $g/jupiter.png scenes/solar-system.xml --time 30 "${small[@]}" $(where Jupiter 30)
# shellcheck disable=SC2046
render $g/saturn.png scenes/solar-system.xml --time 30 "${small[@]}" $(where Saturn 30)
render $g/inner-system.png scenes/solar-system.xml --time 30 "${small[@]}" \
    --camera-position=0,30,48 --camera-look-at=0,0,-6 --fov=60
render $g/primitives.png scenes/primitives.xml --time 3 "${small[@]}"
render $g/lights.png scenes/lights.xml --time 2 "${small[@]}"
render $g/instancing-100k.png scenes/instancing-100k.xml --time 5 "${small[@]}"
render $g/grid-32-animated.png scenes/bench/grid-32-animated.xml --time 1 "${small[@]}"
render $g/grid-64-animated.png scenes/bench/grid-64-animated.xml --time 1 "${small[@]}"

# The generator table in the README: one still scene per primitive.
mkdir -p docs/images/primitives
for p in plane box sphere cone cylinder torus ring teapot; do
    render docs/images/primitives/$p.png scenes/primitives/$p.xml --msaa 4
done
