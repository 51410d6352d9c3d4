#!/usr/bin/env python3
"""Writes cena's solar-system demo in both XML dialects, plus a table of
every compressed value:

    scripts/make-solar-system.py          # from the repository root

  scenes/solar-system.xml        course dialect (<world>), equirect star skybox
  scenes/solar-system-2021.xml   2021 dialect (<scene>), six-face star skybox
  scenes/solar-system.md         the laws and the resulting numbers

The physical data and the compression laws are in solar_data.py. The output
is deterministic (seeded), so re-running it changes nothing unless the
script does.
"""

import math
import os
import random
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))

import solar_data as S  # noqa: E402
from scene_xml import (Group, Light, Material, Model, Scene, Scene2021Writer,  # noqa: E402
                       WorldWriter, num, write)

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
Y = (0, 1, 0)
TILT_AXIS = (0, 0, 1)  # every obliquity leans the north pole towards −X


def planet_material(b):
    """Lit by the Sun only: a low ambient keeps night sides dark but not black."""
    return Material(diffuse=(255, 255, 255), ambient=(24, 24, 24),
                    specular=(b.specular,) * 3, emissive=(0, 0, 0), shininess=b.shininess)


def orbit_period_s(years):
    return years * S.SECONDS_PER_YEAR


def spin_period_s(days):
    return days * S.SECONDS_PER_DAY


def phase(body):
    return S.start_longitude(body)


def sphere(texture, material, r, file="models/sphere.3d"):
    return Group(transforms=[("scale", (r, r, r))], models=[Model(file, texture, material)])


def moon_group(planet, m):
    """A moon on a circular orbit; the orbit's rotation also turns the moon,
    so it keeps one face to its planet (all these moons are tidally locked)."""
    d, r = S.moon_distance(planet, m), S.moon_radius(m)
    period = spin_period_s(m.orbit[1])
    ts = [("rotate", phase(m), Y), ("spin", period, Y), ("translate", (d, 0, 0)),
          ("scale", (r, r, r))]
    if getattr(m, "inclination_deg", 0.0):
        ts.insert(0, ("rotate", m.inclination_deg, (1, 0, 0)))
    file = "models/sphere-lo.3d"
    return Group(m.name, ts, [Model(file, f"textures/{m.texture}", planet_material(m))])


def planet_system(p):
    """Orbit (with a counter-rotation so the tilt axis keeps its direction in
    space, giving seasons), then the tilted spinning body, its moons, rings."""
    a, years = p.orbit
    d, r = S.distance(a), S.radius(p.radius_km)
    period, ph = orbit_period_s(years), phase(p)
    orbit = [("rotate", ph, Y), ("spin", period, Y), ("translate", (d, 0, 0)),
             ("spin", period, (0, -1, 0)), ("rotate", -ph, Y)]
    body = Group(p.name, [("rotate", p.tilt_deg, TILT_AXIS), ("spin", spin_period_s(p.rotation_days), Y)],
                 children=[sphere(f"textures/{p.texture}", planet_material(p), r)])
    children = [body]
    # Moons other than ours orbit in their planet's equatorial plane.
    equatorial = [moon_group(p, m) for m in p.moons if p.name != "Earth"]
    if p.name == "Saturn":
        rings = Group("Saturn rings", [("scale", (r, r, r))],
                      [Model("models/saturn-ring.3d", "textures/saturn-rings.jpg",
                             Material((255, 255, 255), (110, 110, 110), (0, 0, 0), (0, 0, 0), 0))])
        equatorial.insert(0, rings)
    if equatorial:
        children.append(Group(f"{p.name} equator", [("rotate", p.tilt_deg, TILT_AXIS)],
                              children=equatorial))
    if p.name == "Earth":
        children.extend(moon_group(p, m) for m in p.moons)
    return Group(f"{p.name} system", orbit, children=children)


def sun():
    r = S.SUN_RADIUS
    mat = Material((0, 0, 0), (0, 0, 0), (0, 0, 0), (255, 255, 255), 0)
    return Group("Sun", [("rotate", S.SUN.tilt_deg, TILT_AXIS), ("spin", spin_period_s(S.SUN.rotation_days), Y)],
                 children=[sphere("textures/sun.jpg", mat, r)])


def asteroid_belt():
    """Asteroids between 2.2 and 3.2 AU, each on its Kepler period
    (T = a^1.5 years), with its own start, height, size, shape and spin."""
    rnd = random.Random(S.BELT["seed"])
    mat = Material((255, 255, 255), (24, 24, 24), (0, 0, 0), (0, 0, 0), 0)
    model = Model("models/asteroid.3d", "textures/asteroid.jpg", mat)
    rocks = []
    for _ in range(S.BELT["count"]):
        a = rnd.uniform(S.BELT["inner_au"], S.BELT["outer_au"])
        d = S.distance(a)
        period = orbit_period_s(a ** 1.5)
        size = 0.06 + 0.22 * rnd.random() ** 3
        shape = tuple(size * rnd.uniform(0.6, 1.4) for _ in range(3))
        axis = tuple(rnd.uniform(-1, 1) for _ in range(3))
        if max(abs(c) for c in axis) < 1e-3:
            axis = (0, 1, 0)
        rocks.append(Group(transforms=[
            ("rotate", rnd.uniform(0, 360), Y),
            ("spin", period, Y),
            ("translate", (d, rnd.gauss(0, 0.6), 0)),
            ("rotate", rnd.uniform(0, 360), axis),
            ("spin", rnd.uniform(2, 12), tuple(c * rnd.choice((-1, 1)) for c in axis)),
            ("scale", shape),
        ], models=[model]))
    return Group("Asteroid belt", children=rocks, compact=True)


def kepler_points(a_au, e, n, t_peri_fraction):
    """Points on the ellipse at equal steps of time (mean anomaly), so the
    Catmull-Rom loop, which takes equal time per segment, speeds up near
    perihelion as Kepler says. Radii go through the same compression law
    as the planets. The first point is where the comet is at t = 0."""
    pts = []
    for k in range(n):
        mean = 2 * math.pi * (k / n - t_peri_fraction)
        ecc = mean
        for _ in range(50):  # Newton on Kepler's equation E - e sin E = M
            ecc -= (ecc - e * math.sin(ecc) - mean) / (1 - e * math.cos(ecc))
        true = 2 * math.atan2(math.sqrt(1 + e) * math.sin(ecc / 2), math.sqrt(1 - e) * math.cos(ecc / 2))
        r_au = a_au * (1 - e * math.cos(ecc))
        d = S.distance(r_au) if r_au >= 0.2 else S.distance(0.2)
        pts.append((d * math.cos(true), 0.0, -d * math.sin(true)))
    return pts


def comet():
    c = S.COMET
    pts = kepler_points(c["a_au"], c["e"], c["points"], c["perihelion_t"] / c["period_s"])
    s = c["size"]
    mat = Material((255, 255, 255), (40, 40, 40), (120, 120, 120), (20, 24, 30), 40)
    nucleus = Group("Comet nucleus", [("rotate", -90, (1, 0, 0)), ("scale", (s, s, s))],
                    [Model("models/comet.3d", "textures/comet.jpg", mat)])
    return Group("Comet", [("rotate", c["perihelion_lon_deg"], Y), ("rotate", c["inclination_deg"], (1, 0, 0)),
                           ("curve", c["period_s"], pts, True)], children=[nucleus])


def camera():
    """An overview from above the ecliptic on the +Z side: the Sun in the
    middle, the planets spread round its far side (see LONGITUDE_AT_README)
    with their lit faces towards the camera, the belt arching round."""
    return ((0.0, 45.0, 60.0), (0.0, -5.0, -50.0), (0, 1, 0), 60.0, 0.5, 3000.0)


def build():
    S.check_layout()
    groups = [sun()] + [planet_system(p) for p in S.PLANETS] + [asteroid_belt(), comet()]
    light = Light("point", pos=(0, 0, 0), diffuse=(255, 250, 240), ambient=(0, 0, 0),
                  specular=(255, 255, 255))
    faces = {f: f"textures/stars-{f}.jpg" for f in ("top", "bottom", "left", "right", "front", "back")}
    comment = (" cena's solar-system demo. Generated by scripts/make-solar-system.py: edit that,\n"
               " not this file. Time: 1 Earth year = {y:g} s for orbits round the Sun; 1 Earth day\n"
               " = {d:g} s for spins and moons. Sizes and distances: see scenes/solar-system.md.\n"
               ).format(y=S.SECONDS_PER_YEAR, d=S.SECONDS_PER_DAY)
    return Scene(camera(), [light], groups, window=(1280, 720),
                 skybox_equirect="textures/stars.jpg", skybox_faces=("models/skybox.3d", faces),
                 comment=comment)


def table():
    rows = ["| body | radius (scene) | distance (scene) | orbit period (s) | spin period (s) | tilt (°) |",
            "|---|---|---|---|---|---|",
            f"| Sun | {num(S.SUN_RADIUS, 2)} | 0 | – | {num(spin_period_s(S.SUN.rotation_days), 2)} | {S.SUN.tilt_deg} |"]
    for p in S.PLANETS:
        rows.append(f"| {p.name} | {num(S.radius(p.radius_km), 2)} | {num(S.distance(p.orbit[0]), 2)} | "
                    f"{num(orbit_period_s(p.orbit[1]), 1)} | {num(spin_period_s(p.rotation_days), 2)} | {p.tilt_deg} |")
        for m in p.moons:
            rows.append(f"| ↳ {m.name} | {num(S.moon_radius(m), 2)} | {num(S.moon_distance(p, m), 2)} "
                        f"from {p.name} | {num(spin_period_s(m.orbit[1]), 2)} | (locked) | – |")
    return "\n".join(rows)


def document():
    return f"""# The solar-system demo: how it is compressed

`solar-system.xml` (course dialect) and `solar-system-2021.xml` (2021
dialect) are generated by `scripts/make-solar-system.py` from the data in
`scripts/solar_data.py`; this page is generated with them. Both files hold
the same system; only the skybox differs (one equirectangular image against
six cube faces of the same sky).

## Time: two clocks
- **Orbits round the Sun:** one Earth year = {num(S.SECONDS_PER_YEAR)} s. Mercury laps in
  {num(orbit_period_s(0.2408), 1)} s, Neptune in {num(orbit_period_s(164.8) / 3600, 2)} h: the true ratios.
- **Spins and moons:** one Earth day = {num(S.SECONDS_PER_DAY)} s. Jupiter turns in
  {num(spin_period_s(0.41354), 2)} s, the Moon laps the Earth in {num(spin_period_s(27.322), 1)} s.
- One clock for both would spin the Earth {num(365.25 / S.SECONDS_PER_YEAR, 1)} times a second, which
  strobes at 60 frames per second; within each clock every ratio is true.
- Venus and Uranus turn backwards through their obliquities (177.4°, 97.8°),
  as the IAU defines them. Every tilt leans towards −X and keeps its direction
  in space through the year (the orbit's rotation is undone), so seasons work.

## Sizes: a square-root law
radius = (radius_km / 6371) ^ {S.SIZE_POWER}: the Earth is 1 unit, the Sun
{num(S.SUN_RADIUS, 1)}, Jupiter {num(S.radius(69_911), 2)}. Moonlets (Phobos, Deimos) are drawn at
{S.MIN_RADIUS}.

## Distances: a Box-Cox law between linear and logarithmic
d(a) = {num(S.MERCURY_DISTANCE, 2)} + {S.DIST_SCALE} · (a^{S.DIST_POWER} − 0.387^{S.DIST_POWER}) / {S.DIST_POWER}, with a
in AU: Mercury sits {S.SUN_CLEARANCE} units outside the Sun's surface and the
constants are the smallest round ones for which no moon system touches its
neighbours (the generator checks this and refuses a layout that does).
Moons sit at R · (1 + {S.MOON_SPREAD} · √(a_moon / R_planet)) from their planet's
centre, R being the planet's scene radius.

## The rest
- **Asteroid belt:** {S.BELT['count']} asteroids between {S.BELT['inner_au']} and {S.BELT['outer_au']} AU, each
  on its Kepler period (a^1.5 years), with its own start, height, size,
  shape (a stretched low-poly sphere) and tumble.
- **Comet:** the course teapot patch (tessellation 4) on a fictional orbit
  (a = {S.COMET['a_au']} AU, e = {S.COMET['e']}, once every {num(S.COMET['period_s'])} s), a Catmull-Rom loop through
  {S.COMET['points']} points at equal steps of time so it speeds up near perihelion
  (at t = {num(S.COMET['perihelion_t'])} s); `align` turns its spout along its path.
- **Saturn's rings:** the ring primitive from 1.24 to 2.33 Saturn radii (C ring
  to F ring), textured with the generated radial band profile.
- **Light:** one point light at the Sun's centre; the Sun itself is emissive.

## The numbers
{table()}
"""


def main():
    scene = build()
    write(os.path.join(ROOT, "scenes", "solar-system.xml"), WorldWriter().scene(scene))
    write(os.path.join(ROOT, "scenes", "solar-system-2021.xml"), Scene2021Writer().scene(scene))
    write(os.path.join(ROOT, "scenes", "solar-system.md"), document())


if __name__ == "__main__":
    main()
