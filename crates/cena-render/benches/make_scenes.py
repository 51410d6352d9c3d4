#!/usr/bin/env python3
"""Writes the renderer's benchmark scenes (see docs/performance.md).

    make_scenes.py OUT_DIR

OUT_DIR gets instances_10000.xml, instances_100000.xml and instances_1000000.xml (a square grid of
`sphere 1 32 32`, 3 units apart, all in view), and lights_N.xml for N in
1, 8, 64, 256 (one sphere lit by N point lights around it). Make the model
with `cena generate sphere 1 32 32 OUT_DIR/sphere_1_32_32.3d`.
"""
import math
import sys
from pathlib import Path

MODEL = "sphere_1_32_32.3d"


def grid(count: int) -> str:
    side = math.ceil(math.sqrt(count))
    extent = side * 3.0
    groups = []
    for i in range(count):
        x = (i % side) * 3.0 - extent / 2
        z = (i // side) * 3.0 - extent / 2
        groups.append(
            f'  <group><transform><translate x="{x}" y="0" z="{z}"/></transform>'
            f'<models><model file="{MODEL}"/></models></group>'
        )
    dist = extent * 0.9
    return (
        '<world>\n  <window width="1280" height="720"/>\n'
        f'  <camera><position x="0" y="{dist}" z="{dist * 0.6}"/><lookAt x="0" y="0" z="0"/>'
        f'<projection fov="60" near="1" far="{dist * 4}"/></camera>\n'
        '  <lights><light type="directional" dirx="1" diry="2" dirz="1"/></lights>\n'
        + "\n".join(groups)
        + "\n</world>\n"
    )


def lights(n: int) -> str:
    ls = []
    for i in range(n):
        a = 2 * math.pi * i / n
        ls.append(f'<light type="point" posx="{4 * math.cos(a)}" posy="2" posz="{4 * math.sin(a)}"/>')
    return (
        '<world>\n  <window width="1280" height="720"/>\n'
        '  <camera><position x="0" y="2" z="4"/><lookAt x="0" y="0" z="0"/></camera>\n'
        "  <lights>" + "".join(ls) + "</lights>\n"
        f'  <group><models><model file="{MODEL}"/></models></group>\n</world>\n'
    )


def main() -> None:
    if len(sys.argv) != 2:
        sys.exit(__doc__)
    out = Path(sys.argv[1])
    out.mkdir(parents=True, exist_ok=True)
    for count in (10_000, 100_000, 1_000_000):
        (out / f"instances_{count}.xml").write_text(grid(count))
    for n in (1, 8, 64, 256):
        (out / f"lights_{n}.xml").write_text(lights(n))


if __name__ == "__main__":
    main()
