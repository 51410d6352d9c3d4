#!/usr/bin/env python3
"""Writes the scale scenes of issue 22: N model instances, each a group with
a translate and a model, in one of three layouts, into a folder:

    scripts/make-big.py OUT_DIR 1000000 flat      # N sibling groups in one file
    scripts/make-big.py OUT_DIR 1000000 nested    # groups of 1,000 under 1 group each
    scripts/make-big.py OUT_DIR 1000000 include   # a 1,000-group file included N/1,000 times

Writes OUT_DIR/big-N-LAYOUT.xml (and big-part-1000.xml for `include`) and
OUT_DIR/tri.3d, a one-triangle model. The instances sit on a square grid
in the XZ plane, seen from above. Measured in docs/performance.md
("Huge scenes"). Streams its output, so 4 M instances need no memory.
"""

import math
import os
import sys

TRI = "3\n1\n0 0 0 0 1 0 0 0\n0 0 1 0 1 0 0 1\n1 0 0 0 1 0 1 0\n0 1 2\n"
PART = 1000


def header(out, n):
    side = max(1, math.isqrt(n - 1) + 1)
    h = side * 1.0
    out.write("<world>\n")
    out.write('  <window width="256" height="256"/>\n')
    out.write(
        f'  <camera><position x="{side / 2}" y="{h}" z="{side / 2 + 0.01}"/>'
        f'<lookAt x="{side / 2}" y="0" z="{side / 2}"/><up x="0" y="0" z="-1"/>'
        f'<projection fov="60" near="1" far="{2 * h + 10}"/></camera>\n'
    )
    out.write(
        '  <lights><light type="directional" dirX="0" dirY="1" dirZ="0"/></lights>\n'
    )
    return side


def group(out, x, z, indent="  ", model="tri.3d"):
    out.write(
        f'{indent}<group><transform><translate x="{x}" y="0" z="{z}"/></transform>'
        f'<models><model file="{model}"/></models></group>\n'
    )


def main():
    if len(sys.argv) != 4 or sys.argv[3] not in ("flat", "nested", "include"):
        sys.exit(__doc__)
    folder, n, layout = sys.argv[1], int(sys.argv[2]), sys.argv[3]
    os.makedirs(folder, exist_ok=True)
    with open(os.path.join(folder, "tri.3d"), "w") as f:
        f.write(TRI)
    path = os.path.join(folder, f"big-{n}-{layout}.xml")
    with open(path, "w", buffering=1 << 20) as out:
        side = header(out, n)
        if layout == "flat":
            for i in range(n):
                group(out, i % side, i // side)
        elif layout == "nested":
            for block in range(0, n, PART):
                out.write("  <group>\n")
                for i in range(block, min(n, block + PART)):
                    group(out, i % side, i // side, "    ")
                out.write("  </group>\n")
        else:
            part = os.path.join(folder, f"big-part-{PART}.xml")
            with open(part, "w") as p:
                p.write("<world>\n")
                for i in range(PART):
                    group(p, i % 32, i // 32)
                p.write("</world>\n")
            for block in range(n // PART):
                bx, bz = (block % (side // 32 + 1)) * 32, (block // (side // 32 + 1)) * 32
                out.write(
                    f'  <group><transform><translate x="{bx}" y="0" z="{bz}"/></transform>'
                    f'<input file="big-part-{PART}.xml"/></group>\n'
                )
        out.write("</world>\n")
    print(path)


if __name__ == "__main__":
    main()
