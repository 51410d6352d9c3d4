"""Physical data and the compression laws of cena's solar-system demo.

Kept apart from the XML writers so the numbers can be read (and checked)
on their own. Sources: NASA planetary fact sheets (radii, semi-major axes,
sidereal periods, obliquities), rounded.
"""

import math

# --- The two clocks -------------------------------------------------------
# Orbits of the planets (and the belt) round the Sun run on the orbital
# clock; every spin and every moon's orbit runs on the local clock. Each
# clock keeps true ratios between the periods it drives. One clock for both
# would spin the Earth six times a second, which strobes at 60 frames/s.
SECONDS_PER_YEAR = 60.0  # orbital clock: one Earth year
SECONDS_PER_DAY = 2.5  # local clock: one Earth day (sidereal)

# --- Sizes ------------------------------------------------------------------
# radius_scene = (radius_km / 6371) ** SIZE_POWER: the Earth is 1 unit, the
# Sun 10.4, Jupiter 3.3. Moons are drawn MOON_SIZE times that (the Moon 0.31),
# because their orbits are compressed harder than the planets' and would
# otherwise touch; moonlets get at least MIN_RADIUS.
SIZE_POWER = 0.5
MOON_SIZE = 0.6
MIN_RADIUS = 0.1

# --- Distances ----------------------------------------------------------------
# A Box-Cox power law between linear and logarithmic, anchored at Mercury:
#   d(a) = MERCURY_DISTANCE + DIST_SCALE * (a**P - a_mercury**P) / P
# It spreads the crowded inner system and pulls in the outer planets, and
# leaves room for each planet's moon system (checked by the generator).
DIST_POWER = 0.25
DIST_SCALE = 20.0
SUN_CLEARANCE = 5.0  # Mercury's orbit this far outside the Sun's surface

# Moons: distance from the planet's centre, in units of the planet's scene
# radius, is 1 + MOON_SPREAD * sqrt(a_moon / radius_planet_true).
MOON_SPREAD = 0.38

# Starting longitudes: chosen so that at README_TIME (the README frame) the
# planets are spread round the far side of the Sun from the overview camera,
# where it sees their lit faces. Longitude 90° is −Z (away from the camera),
# 0° is +X. Moons start at longitudes derived from their names.
README_TIME = 30.0
LONGITUDE_AT_README = {"Mercury": 150.0, "Venus": 35.0, "Earth": 118.0, "Mars": 62.0,
                       "Jupiter": 150.0, "Saturn": 28.0, "Uranus": 118.0, "Neptune": 65.0}


class Body:
    """A planet or moon as the fact sheets give it."""

    def __init__(self, name, radius_km, texture, orbit, rotation_days, tilt_deg,
                 moons=(), specular=0, shininess=0):
        self.name = name
        self.radius_km = radius_km
        self.texture = texture
        # Planets: semi-major axis in AU and period in years.
        # Moons: semi-major axis in km and period in days.
        self.orbit = orbit
        self.rotation_days = rotation_days
        self.tilt_deg = tilt_deg
        self.moons = list(moons)
        self.specular = specular
        self.shininess = shininess


def moon(name, radius_km, texture, a_km, period_days, inclination_deg=0.0):
    b = Body(name, radius_km, texture, (a_km, period_days), period_days, 0.0)
    b.inclination_deg = inclination_deg
    return b


SUN = Body("Sun", 696_340, "sun.jpg", None, 25.05, 7.25)

PLANETS = [
    Body("Mercury", 2_439.7, "mercury.jpg", (0.387, 0.2408), 58.646, 0.03),
    # Obliquities above 90° make a rotation retrograde (Venus, Uranus).
    Body("Venus", 6_051.8, "venus.jpg", (0.723, 0.6152), 243.02, 177.4),
    Body("Earth", 6_371.0, "earth.jpg", (1.000, 1.0), 0.99727, 23.44,
         [moon("Moon", 1_737.4, "moon.jpg", 384_400, 27.322, 5.1)],
         specular=40, shininess=24),
    Body("Mars", 3_389.5, "mars.jpg", (1.524, 1.8808), 1.02596, 25.19,
         [moon("Phobos", 11.3, "phobos.jpg", 9_376, 0.3189),
          moon("Deimos", 6.2, "deimos.jpg", 23_463, 1.2624)]),
    Body("Jupiter", 69_911, "jupiter.jpg", (5.203, 11.862), 0.41354, 3.13,
         [moon("Io", 1_821.6, "io.jpg", 421_700, 1.769),
          moon("Europa", 1_560.8, "europa.jpg", 671_034, 3.551),
          moon("Ganymede", 2_634.1, "ganymede.jpg", 1_070_412, 7.155),
          moon("Callisto", 2_410.3, "callisto.jpg", 1_882_709, 16.689)]),
    Body("Saturn", 58_232, "saturn.jpg", (9.537, 29.457), 0.44401, 26.73,
         [moon("Titan", 2_574.7, "titan.jpg", 1_221_870, 15.945)]),
    Body("Uranus", 25_362, "uranus.jpg", (19.19, 84.01), 0.71833, 97.77),
    Body("Neptune", 24_622, "neptune.jpg", (30.07, 164.8), 0.67125, 28.32),
]

# The main belt between 2.2 and 3.2 AU.
BELT = {"count": 2400, "inner_au": 2.2, "outer_au": 3.2, "seed": 4242}

# A fictional short-period comet: a, e in AU, its own period in seconds,
# and the time at which it passes perihelion (near the README frame, t = 30).
COMET = {"a_au": 3.2, "e": 0.88, "period_s": 120.0, "perihelion_t": 34.0,
         "inclination_deg": 14.0, "perihelion_lon_deg": 200.0, "points": 48,
         "size": 0.12}


def start_longitude(body):
    """Degrees about +Y at t = 0: planets from LONGITUDE_AT_README, moons
    from a hash of their name (fixed, but not lined up)."""
    import zlib
    if body.name in LONGITUDE_AT_README:
        years = body.orbit[1]
        return (LONGITUDE_AT_README[body.name] - 360.0 * README_TIME / (years * SECONDS_PER_YEAR)) % 360.0
    return float(zlib.crc32(body.name.encode()) % 360)


def radius(radius_km):
    return (radius_km / 6371.0) ** SIZE_POWER


def moon_radius(m):
    return max(MOON_SIZE * radius(m.radius_km), MIN_RADIUS)


SUN_RADIUS = radius(SUN.radius_km)
MERCURY_DISTANCE = SUN_RADIUS + SUN_CLEARANCE


def _boxcox(a):
    return a ** DIST_POWER / DIST_POWER


def distance(a_au):
    return MERCURY_DISTANCE + DIST_SCALE * (_boxcox(a_au) - _boxcox(PLANETS[0].orbit[0]))


def moon_distance(planet, m):
    return radius(planet.radius_km) * (1.0 + MOON_SPREAD * math.sqrt(m.orbit[0] / planet.radius_km))


def ring_outer(planet):
    """Saturn's F ring at 2.33 planet radii (the ring model's outer edge)."""
    return 2.33 * radius(planet.radius_km) if planet.name == "Saturn" else 0.0


def system_extent(planet):
    """How far from the planet's centre anything of its system reaches."""
    reach = max(radius(planet.radius_km), ring_outer(planet))
    for m in planet.moons:
        reach = max(reach, moon_distance(planet, m) + moon_radius(m))
    return reach


def check_layout():
    """Fails loudly if any two things could ever touch: moons of one planet,
    neighbouring planet systems, the belt and its neighbours."""
    problems = []
    for p in PLANETS:
        rp = radius(p.radius_km)
        prev_edge, prev_name = max(rp, ring_outer(p)), p.name
        for m in sorted(p.moons, key=lambda m: m.orbit[0]):
            d, rm = moon_distance(p, m), moon_radius(m)
            if d - rm < prev_edge + 0.05:
                problems.append(f"{m.name} ({d:.2f} ± {rm:.2f}) touches {prev_name} ({prev_edge:.2f})")
            prev_edge, prev_name = d + rm, m.name
    zones = [("Sun", 0.0, SUN_RADIUS)]
    for p in PLANETS:
        d, e = distance(p.orbit[0]), system_extent(p)
        zones.append((p.name, d - e, d + e))
        if p.name == "Mars":
            zones.append(("belt", distance(BELT["inner_au"]) - 0.4, distance(BELT["outer_au"]) + 0.4))
    for (n1, _, hi), (n2, lo, _) in zip(zones, zones[1:]):
        if lo < hi + 0.3:
            problems.append(f"{n1} (out to {hi:.2f}) and {n2} (from {lo:.2f}) overlap")
    if problems:
        raise SystemExit("solar-system layout does not fit:\n  " + "\n  ".join(problems))
