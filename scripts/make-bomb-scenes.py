#!/usr/bin/env python3
"""Writes the expansion bombs of the bad-input corpus (tests/bad/bomb_*.xml
and their levels in tests/bad/ok/bomb/): small files that include each
other so often that the scene would expand to far more than the loader's
budget (docs/robustness.md, "Bounded expansion"). Each must be refused in
well under a second while reading only a few kilobytes.

    python3 scripts/make-bomb-scenes.py      # rewrites the files in place
"""

from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent / "tests" / "bad"
LEVELS = ROOT / "ok" / "bomb"

CAMERA = (
    '  <camera><position x="0" y="0" z="5"/><lookAt x="0" y="0" z="0"/>'
    '<up x="0" y="1" z="0"/></camera>\n'
)


def world(body, camera=False):
    return '<world>\n' + (CAMERA if camera else '') + body + '</world>\n'


def includes(target, times):
    lines = ''.join(f'    <input file="{target}"/>\n' for _ in range(times))
    return '  <group>\n' + lines + '  </group>\n'


LEAF = '  <group>\n    <models><model file="../tri.3d"/></models>\n  </group>\n'


def chain(name, levels, fan_out, leaf, comment):
    """`name` includes level 2 `fan_out` times, level 2 level 3, ...; the
    last level is `leaf`."""
    for level in range(2, levels + 1):
        path = LEVELS / f"{name}_{level}.xml"
        if level == levels:
            path.write_text(world(leaf))
        else:
            path.write_text(world(includes(f"{name}_{level + 1}.xml", fan_out)))
    top = world(includes(f"ok/bomb/{name}_2.xml", fan_out), camera=True)
    (ROOT / f"{name}.xml").write_text(f"<!-- {comment} -->\n" + top)


def main():
    LEVELS.mkdir(parents=True, exist_ok=True)
    chain(
        "bomb_include", 9, 10, LEAF,
        "9 files, each including the next ten times: 10^8 groups and models",
    )
    chain(
        "bomb_wide", 4, 1000, LEAF,
        "4 files, each including the next a thousand times: 10^9 groups and models",
    )
    points = ''.join(
        f'        <point x="{i % 10}" y="0" z="{i // 10}"/>\n' for i in range(1000)
    )
    curve = (
        '  <group>\n    <transform>\n      <translate time="10">\n' + points
        + '      </translate>\n    </transform>\n'
        '    <models><model file="../tri.3d"/></models>\n  </group>\n'
    )
    chain(
        "bomb_curve_points", 4, 100, curve,
        "a 1,000-point curve included 100^3 times: 10^9 curve points",
    )


if __name__ == "__main__":
    main()
