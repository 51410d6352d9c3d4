#!/usr/bin/env bash
# Regenerates every .3d model the committed scenes use, with cena's own
# generator in the course command-line form. Run from anywhere:
#
#   scripts/make-models.sh            # builds the generator (release) first
#   GENERATOR=path/to/generator scripts/make-models.sh
#
# The teapot patch comes from the course material: $CENA_SHARED/course/teapot.patch
# (CENA_SHARED defaults to ../shared next to the workspace).
set -euo pipefail

root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
out="$root/scenes/models"
shared="${CENA_SHARED:-$root/../shared}"
teapot="$shared/course/teapot.patch"

if [[ -z "${GENERATOR:-}" ]]; then
    cargo build --quiet --release --manifest-path "$root/Cargo.toml" -p cena --bin generator
    GENERATOR="$root/target/release/generator"
fi

gen() {
    local file="$1"
    shift
    "$GENERATOR" "$@" "$out/$file"
    printf '%-22s generator %s\n' "$file" "$*"
}

mkdir -p "$out"
# Planets and moons: the sphere primitive at two levels of detail.
gen sphere.3d          sphere 1 32 32
gen sphere-lo.3d       sphere 1 16 12
# A few faceted triangles per asteroid; instances vary scale per axis.
gen asteroid.3d        sphere 1 6 4
# Saturn's rings from the C ring (1.24 Saturn radii) to the F ring (2.33).
gen saturn-ring.3d     ring 1.24 2.33 96
# The 2021 dialect's skybox: one strip per face, six equal blocks, in the
# 2021 layout (its top image has -Z up).
gen skybox.3d          box 2 1 --uv 2021
# The primitives showcase.
gen plane.3d           plane 2 8
gen box.3d             box 2 4
gen cone.3d            cone 1 2 32 8
gen cylinder.3d        cylinder 1 2 32 4
gen torus.3d           torus 1 0.35 48 24
gen ring.3d            ring 0.5 1 48
# The light showcase's floor: fine enough for per-vertex spot lighting.
gen floor.3d           plane 24 48
# The issue-9 benchmark grids.
gen sphere-20.3d       sphere 1 20 20
gen sphere-8.3d        sphere 1 8 8
if [[ -f "$teapot" ]]; then
    # The comet's nucleus and the showcase teapot, at low tessellation.
    gen comet.3d       patch "$teapot" 4
    gen teapot.3d      patch "$teapot" 8
else
    echo "skipping comet.3d and teapot.3d: $teapot not found (set CENA_SHARED)" >&2
fi
