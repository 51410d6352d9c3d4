#!/usr/bin/env python3
"""Where a body of the solar-system demo is at a time, as `cena render`
camera flags that frame it:

    scripts/solar_where.py Earth 30
    --camera-position=12.1,3.4,-40.2 --camera-look-at=10.9,0,-36.3 --fov=40

It uses the same data and laws as make-solar-system.py, so the gallery's
close-ups follow the planets wherever the orbits take them.
"""

import math
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))

import solar_data as S  # noqa: E402


def planet_position(p, t):
    """The orbit group's transforms: rotate(phase), rotate(360 t / T) about +Y,
    then translate (d, 0, 0). A rotation by θ about +Y takes (d, 0, 0) to
    (d cos θ, 0, −d sin θ)."""
    phase = S.start_longitude(p)
    theta = math.radians(phase + 360.0 * t / (p.orbit[1] * S.SECONDS_PER_YEAR))
    d = S.distance(p.orbit[0])
    return (d * math.cos(theta), 0.0, -d * math.sin(theta))


def camera_for(name, t):
    p = next((p for p in S.PLANETS if p.name == name), None)
    if p is None:
        names = ", ".join(p.name for p in S.PLANETS)
        raise SystemExit(f"solar_where.py: no planet {name!r}; expected one of {names}")
    x, y, z = planet_position(p, t)
    reach = S.system_extent(p)
    # Stand sunward of the planet and above it, so its lit face shows.
    d = math.hypot(x, z)
    ux, uz = x / d, z / d
    back = 2.6 * reach + 2.0
    eye = (x - ux * back * 0.8 + uz * back * 0.45, back * 0.5, z - uz * back * 0.8 - ux * back * 0.45)
    fmt = lambda v: ",".join(f"{c:.3f}" for c in v)  # noqa: E731
    return f"--camera-position={fmt(eye)} --camera-look-at={fmt((x, y, z))} --fov=40"


def main(argv):
    if len(argv) != 3:
        raise SystemExit("usage: solar_where.py PLANET TIME")
    print(camera_for(argv[1], float(argv[2])))


if __name__ == "__main__":
    main(sys.argv)
