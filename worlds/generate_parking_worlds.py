#!/usr/bin/env python3
"""Writes the MJCF, survey and level list of the three large worlds of the total-station
research's scenes: building_parking, underground_parking and flyover.

Their geometry repeats (pillar grids, rows of cars, window bays, cone pairs every 3 m along
the route), so it is generated from a few numbers rather than typed. Re-run after changing a
number, then regenerate the floor plans (`slamsim floorplan WORLD` per level, see each
world's levels.yaml) and commit all of it: tests check the floor plans against the MJCF.

Conventions shared with the hand-written worlds:
- driving surfaces (floor planes, ramps, deck slabs: contype 1) sit in <worldbody>; the
  static geoms the chassis can meet (contype 2: walls, pillars, curbs, benches) sit in one
  static body, `structure`, so contact pruning keeps the rollers away from them; what it
  cannot reach (ceilings, lintels, lights, car cabins) sits in `scenery` without contacts;
- few geoms: MuJoCo 2.2.2's broad phase handles every static geom on every step, so a car
  is four boxes (body, two axles, cabin) and a cone one post;
- axis-aligned faces lie on the 5 cm grid of the floor plans;
- each surveyed control point is also an MJCF site of the same name, on a geom face.
"""
import math
import pathlib

ROOT = pathlib.Path(__file__).resolve().parent

MATERIALS = """  <asset>
    <texture name="concrete_tex" type="2d" builtin="checker" rgb1="0.55 0.55 0.55" rgb2="0.5 0.5 0.5" width="256" height="256"/>
    <material name="floor_mat" texture="concrete_tex" texrepeat="40 40"/>
    <material name="concrete_mat" rgba="0.7 0.7 0.68 1"/>
    <material name="ramp_mat" rgba="0.5 0.5 0.52 1"/>
    <material name="car_mat" rgba="0.3 0.35 0.5 1"/>
    <material name="glass_mat" rgba="0.2 0.25 0.3 1"/>
    <material name="tyre_mat" rgba="0.1 0.1 0.1 1"/>
    <material name="cone_mat" rgba="0.95 0.4 0.1 1"/>
    <material name="frame_mat" rgba="0.4 0.4 0.42 1"/>
    <material name="fixture_mat" rgba="0.6 0.5 0.35 1"/>
  </asset>
"""


def f(*values):
    return " ".join(f"{v:.6g}" for v in values)


class World:
    """Accumulates geoms of a world: driving surfaces in <worldbody>, the rest in structure."""

    def __init__(self, name, comment, extent, center):
        self.name = name
        self.comment = comment
        self.extent = extent
        self.center = center
        self.surfaces = []
        self.structure = []
        self.scenery = []
        self.sites = []
        self.counts = {}

    def _name(self, kind):
        n = self.counts.get(kind, 0)
        self.counts[kind] = n + 1
        return f"{kind}_{n}"

    def floor(self, x, y, hx, hy, z=0.0, name="floor"):
        self.surfaces.append(
            f'    <geom name="{name}" type="plane" pos="{f(x, y, z)}" size="{f(hx, hy, 0.1)}" '
            f'material="floor_mat" contype="1" conaffinity="1" condim="3" friction="1 0.005 0.0001"/>')

    def slab(self, x0, x1, y0, y1, top, thickness=0.3, kind="slab"):
        """A deck the robot drives on (its top face at `top`), also a ceiling from below."""
        self.surfaces.append(
            f'    <geom name="{self._name(kind)}" type="box" pos="{f((x0 + x1) / 2, (y0 + y1) / 2, top - thickness / 2)}" '
            f'size="{f((x1 - x0) / 2, (y1 - y0) / 2, thickness / 2)}" material="concrete_mat" '
            f'contype="1" conaffinity="1" condim="3" friction="1 0.005 0.0001"/>')

    def ramp(self, x0, x1, y0, y1, z0, z1, thickness=0.2):
        """A ramp along +x whose top face rises from z0 at x0 to z1 at x1."""
        run, rise = x1 - x0, z1 - z0
        pitch = math.atan2(rise, run)
        length = math.hypot(run, rise)
        # The top face's centre line passes through the mid point; the box centre lies half a
        # thickness below it, along the face normal.
        cx = (x0 + x1) / 2 + math.sin(pitch) * thickness / 2
        cz = (z0 + z1) / 2 - math.cos(pitch) * thickness / 2
        self.surfaces.append(
            f'    <geom name="{self._name("ramp")}" type="box" pos="{f(cx, (y0 + y1) / 2, cz)}" '
            f'size="{f(length / 2, (y1 - y0) / 2, thickness / 2)}" euler="{f(0, -math.degrees(pitch), 0)}" '
            f'material="ramp_mat" contype="1" conaffinity="1" condim="3" friction="1 0.005 0.0001"/>')
        return math.degrees(pitch)

    def box(self, kind, x0, x1, y0, y1, z0, z1, material="concrete_mat", collide=True):
        geom = (f'      <geom name="{self._name(kind)}" type="box" pos="{f((x0 + x1) / 2, (y0 + y1) / 2, (z0 + z1) / 2)}" '
                f'size="{f((x1 - x0) / 2, (y1 - y0) / 2, (z1 - z0) / 2)}" material="{material}" ')
        if collide:
            self.structure.append(geom + 'contype="2" conaffinity="2"/>')
        else:
            self.scenery.append(geom + 'contype="0" conaffinity="0"/>')

    def pillar(self, x, y, z0, z1, half=0.3):
        self.box("pillar", x - half, x + half, y - half, y + half, z0, z1)

    def car(self, x, y, yaw_deg, z=0.0):
        """A parked car of primitives: body above the ground clearance, cabin, four tyres."""
        name = self._name("car")
        c, s = math.cos(math.radians(yaw_deg)), math.sin(math.radians(yaw_deg))

        def at(dx, dy):
            return x + c * dx - s * dy, y + s * dx + c * dy

        # Body and the tyres (one box per axle) collide; the cabin, out of reach, does not.
        bx, by = at(0, 0)
        self.structure.append(
            f'      <geom name="{name}_body" type="box" pos="{f(bx, by, z + 0.6)}" size="2.2 0.9 0.42" '
            f'euler="0 0 {yaw_deg:g}" material="car_mat" contype="2" conaffinity="2"/>')
        for i, dx in enumerate((1.4, -1.4)):
            tx, ty = at(dx, 0)
            self.structure.append(
                f'      <geom name="{name}_axle{i}" type="box" pos="{f(tx, ty, z + 0.3)}" size="0.3 0.88 0.3" '
                f'euler="0 0 {yaw_deg:g}" material="tyre_mat" contype="2" conaffinity="2"/>')
        cx, cy = at(-0.2, 0)
        self.scenery.append(
            f'      <geom name="{name}_cabin" type="box" pos="{f(cx, cy, z + 1.27)}" size="1.2 0.8 0.25" '
            f'euler="0 0 {yaw_deg:g}" material="glass_mat" contype="0" conaffinity="0"/>')

    def cone(self, x, y, z=0.0):
        """A traffic cone as one square post 0.6 m high, on the 5 cm grid so the floor plan is
        exact for it, as for the walls (one geom: MuJoCo's per-step cost grows with each)."""
        self.structure.append(
            f'      <geom name="{self._name("cone")}" type="box" pos="{f(x, y, z + 0.3)}" size="0.1 0.1 0.3" '
            f'material="cone_mat" contype="2" conaffinity="2"/>')

    def cones_along(self, points, z_of=lambda x, y: 0.0, spacing=3.0, offset=0.9):
        """Cone pairs every `spacing` m along the polyline, `offset` m either side of it."""
        placed = []
        carry = spacing / 2
        for (ax, ay), (bx, by) in zip(points, points[1:]):
            length = math.hypot(bx - ax, by - ay)
            ux, uy = (bx - ax) / length, (by - ay) / length
            d = carry
            while d < length:
                px, py = ax + ux * d, ay + uy * d
                for side in (-1, 1):
                    cx, cy = px - uy * offset * side, py + ux * offset * side
                    self.cone(cx, cy, z_of(cx, cy))
                    placed.append((cx, cy))
                d += spacing
            carry = d - length
        return placed

    def control_point(self, name, x, y, z):
        self.sites.append(f'      <site name="{name}" pos="{f(x, y, z)}" size="0.03" rgba="1 0 0 1"/>')
        return {"name": name, "x": x, "y": y, "z": z}

    def xml(self):
        light_z = self.center[2] + 8
        lines = [f"<!-- {self.comment}", "     Generated by worlds/generate_parking_worlds.py; edit the script, not this file. -->",
                 f'<mujoco model="{self.name}">', MATERIALS.rstrip("\n"),
                 f'  <statistic extent="{self.extent:g}" center="{f(*self.center)}"/>',
                 "  <worldbody>",
                 f'    <light name="sun" pos="{f(self.center[0], self.center[1], light_z)}" dir="0 0 -1" directional="true" diffuse="0.7 0.7 0.7"/>']
        lines += self.surfaces
        lines += ['    <!-- Everything the robot does not drive on: one static body (contact pruning). -->',
                  '    <body name="structure">']
        lines += self.structure + self.sites
        lines += ["    </body>", '    <!-- Seen by rays and cameras, never touched: no contacts. -->',
                  '    <body name="scenery">']
        lines += self.scenery
        lines += ["    </body>", "  </worldbody>", "</mujoco>", ""]
        return "\n".join(lines)


def write_survey(path, comment, points, stations):
    lines = [f"# {line}" for line in comment.split("\n")]
    lines.append("# Generated by worlds/generate_parking_worlds.py; edit the script, not this file.")
    lines.append("control_points:")
    for p in points:
        lines.append(f"  - {{name: {p['name']}, x: {p['x']:g}, y: {p['y']:g}, z: {p['z']:g}}}")
    lines.append("stations:")
    for s in stations:
        lines.append(f"  - {{name: {s['name']}, x: {s['x']:g}, y: {s['y']:g}, z: {s['z']:g}, zero_azimuth: 0.0}}")
    path.write_text("\n".join(lines) + "\n")


def write_levels(path, levels):
    """levels.yaml: the floor plan of each level and the slice height it was cut at."""
    lines = ["# Ground-truth floor plans per level: `slamsim floorplan WORLD --height H --out STEM`.",
             "levels:"]
    for name, height, stem in levels:
        lines.append(f"  - {{name: {name}, height: {height:g}, floorplan: {stem}}}")
    path.write_text("\n".join(lines) + "\n")


def building_parking():
    """Two decks of 40 x 20 m joined by a 12 % ramp along the north side."""
    w = World("building_parking",
              "Building parking garage: two decks of 40 x 20 m, 3 m apart, joined by a 25 m ramp of\n"
              "     12 % (6.8 degrees) outside the north wall; pillars on an 8 x 6.5 m grid, 30 parked cars,\n"
              "     an inner wall that hides one half of each deck from the other, cone pairs every 3 m.",
              extent=50, center=(20, 11, 1.5))
    top = 3.0
    w.floor(20, 11.75, 21, 12.5)
    # Upper deck over the whole building, and its landing beyond the ramp's top (x 33..40).
    w.slab(0, 40, 0, 20, top)
    w.slab(33, 40, 20, 23.5, top)
    slope = w.ramp(8, 33, 20, 23.5, 0.0, top)
    # Level 0: perimeter walls up to the deck, with the ramp's doorway (x 4..8) in the north wall.
    for z0, z1 in ((0.0, top - 0.3), (top, top + 2.6)):
        w.box("wall", -0.1, 40.1, -0.1, 0.0, z0, z1)        # south
        w.box("wall", -0.1, 0.0, 0.0, 20.0, z0, z1)         # west
        w.box("wall", 40.0, 40.1, 0.0, 20.0, z0, z1)        # east
    w.box("wall", -0.1, 4.0, 20.0, 20.1, 0.0, top - 0.3)    # north, west of the doorway
    w.box("wall", 8.0, 40.1, 20.0, 20.1, 0.0, top - 0.3)    # north, east of the doorway
    w.box("wall", -0.1, 33.0, 20.0, 20.1, top, top + 2.6)   # upper north wall; the landing is open
    w.box("wall", 40.0, 40.1, 20.0, 23.6, top, top + 1.1)   # landing parapet
    # Ramp curbs; the ramp's outer side and the landing's north edge.
    w.box("curb", 8.0, 33.0, 23.5, 23.6, 0.0, top + 0.3)
    w.box("curb", 33.0, 40.0, 23.5, 23.6, top, top + 1.1)
    # The inner wall on both decks, with a 6 m gap for the aisle.
    for z0, z1 in ((0.0, top - 0.3), (top, top + 2.6)):
        w.box("inner_wall", 19.95, 20.05, 0.0, 7.0, z0, z1)
        w.box("inner_wall", 19.95, 20.05, 13.0, 20.0, z0, z1)
    for z0, z1 in ((0.0, top - 0.3), (top, top + 2.6)):
        for x in (4.0, 12.0, 28.0, 36.0):
            for y in (3.5, 16.5):
                w.pillar(x, y, z0, z1)
    # 15 cars per deck in the bays along the south and north walls, nose to the wall, clear of
    # the pillars and of the lane to the ramp's doorway (x = 6).
    for z in (0.0, top):
        for x in (2.0, 6.0, 9.5, 14.0, 17.5, 23.0, 26.0, 31.0):
            w.car(x, 2.6, 90, z)
        for x in (1.5, 9.5, 15.0, 17.5, 23.0, 25.5, 31.0):
            w.car(x, 17.4, -90, z)
    # The survey route (scenarios/building_parking.yaml): a loop on the lower deck, out through
    # the doorway, up the ramp, and a lap of the upper deck; cones beside both loops.
    lower = [(2.0, 10.0), (37.0, 10.0), (37.0, 12.0), (6.0, 12.0)]
    upper = [(38.0, 21.75), (38.0, 10.0), (3.0, 10.0)]
    w.cones_along(lower)
    w.cones_along(upper, z_of=lambda x, y: top)
    points = [w.control_point("CP1", 40.0, 6.0, 1.2),
              w.control_point("CP2", 0.0, 14.0, 1.2),
              w.control_point("CP3", 28.0 + 0.3, 3.5, 1.5),
              w.control_point("CP4", 40.0, 6.0, top + 1.2),
              w.control_point("CP5", 0.0, 14.0, top + 1.2)]
    stations = [{"name": "TS_L0", "x": 30.0, "y": 11.0, "z": 1.6},
                {"name": "TS_L1", "x": 30.0, "y": 11.0, "z": top + 1.6}]
    return w, points, stations, [("L0", 0.2, "floorplan"), ("L1", top + 0.2, "floorplan_L1")], slope


def underground_parking():
    """A single level of 84 x 52 m under a ceiling, pillars every 8.4 m along six rows of 15 cars."""
    w = World("underground_parking",
              "Underground parking: one level of 84 x 52 m under a 2.6 m ceiling, pillars on an 8.4 x 8 m\n"
              "     grid, six rows of near-identical cars between them, two ramps up to the street, cone\n"
              "     pairs every 3 m along the survey route: repetitive structure that fools scan matching.",
              extent=100, center=(42, 26, 1.3))
    ceiling = 2.6
    w.floor(42, 26, 45, 29)
    w.box("ceiling", -0.1, 84.1, -0.1, 52.1, ceiling, ceiling + 0.3, collide=False)
    w.box("wall", -0.1, 84.1, -0.1, 0.0, 0.0, ceiling)
    w.box("wall", -0.1, 84.1, 52.0, 52.1, 0.0, ceiling)
    w.box("wall", -0.1, 0.0, 0.0, 52.0, 0.0, ceiling)
    w.box("wall", 84.0, 84.1, 0.0, 52.0, 0.0, ceiling)
    # Two exit ramps rising along +x inside the east bays, with curbs.
    for y0 in (4.5, 44.5):
        w.ramp(60.0, 80.0, y0, y0 + 3.5, 0.0, ceiling - 0.4)
        w.box("curb", 60.0, 80.0, y0 - 0.1, y0, 0.0, 0.3)
        w.box("curb", 60.0, 80.0, y0 + 3.5, y0 + 3.6, 0.0, 0.3)
    # Pillars every 8.4 m along the six parking rows (not inside the ramps), three cars in each
    # bay between them; bay 0 stays empty as a cross aisle, and so does the east end.
    rows = ((6.5, 90), (14.5, -90), (22.5, 90), (30.5, -90), (38.5, 90), (46.5, -90))
    for y, yaw in rows:
        for i in range(10):
            x = 2.2 + 8.4 * i
            if (y < 10 or y > 42) and 59.0 < x < 81.0:
                continue
            w.pillar(x, y, 0.0, ceiling)
        for bay in range(1, 6):
            for dx in (1.6, 4.2, 6.8):
                w.car(2.2 + 8.4 * bay + dx, y, yaw)
    route = [(6.4, 10.5), (56.0, 10.5), (56.0, 26.5), (6.4, 26.5), (6.4, 42.5), (56.0, 42.5)]
    w.cones_along(route, spacing=3.0, offset=1.0)
    # Targets at the aisles' ends and on the ceiling, where the aisle's setup sees them over
    # the cars.
    points = [w.control_point("CP1", 0.0, 10.5, 1.2), w.control_point("CP2", 84.0, 26.5, 1.2),
              w.control_point("CP3", 84.0, 42.5, 1.2), w.control_point("CP4", 0.0, 42.5, 1.2),
              w.control_point("CP5", 40.0, 26.5, ceiling)]
    # One setup per aisle of the route, beside it: the car rows hide the other aisles.
    stations = [{"name": "TS1", "x": 30.0, "y": 9.0, "z": 1.5},
                {"name": "TS2", "x": 30.0, "y": 25.0, "z": 1.5},
                {"name": "TS3", "x": 30.0, "y": 41.0, "z": 1.5}]
    return w, points, stations, [("L0", 0.2, "floorplan")], math.degrees(math.atan2(ceiling - 0.4, 20.0))


def flyover():
    """A 220 m enclosed bridge, 4 m wide, windows on both sides, fixtures repeating every 12 m."""
    w = World("flyover",
              "Building flyover: an enclosed bridge corridor 220 m long and 4 m wide, 6 m above the\n"
              "     ground, windows on both sides every 1.5 m above a 0.9 m sill, ceiling lights every 6 m\n"
              "     and benches every 12 m placed symmetrically: long, feature-poor, degenerate along x.",
              extent=240, center=(110, 2, 0))
    length, width, height = 220.0, 4.0, 2.8
    w.floor(length / 2, width / 2, length / 2 + 2, width / 2)
    w.floor(length / 2, width / 2, length / 2 + 60, 60, z=-6.0, name="ground")
    w.box("ceiling", -0.2, length + 0.2, -0.2, width + 0.2, height, height + 0.2, collide=False)
    w.box("end_wall", -0.2, 0.0, 0.0, width, 0.0, height)
    w.box("end_wall", length, length + 0.2, 0.0, width, 0.0, height)
    for y0, y1 in ((-0.2, 0.0), (width, width + 0.2)):
        w.box("sill", -0.2, length + 0.2, y0, y1, 0.0, 0.9)
        w.box("lintel", -0.2, length + 0.2, y0, y1, 2.3, height, collide=False)
        x = 0.0
        while x <= length + 1e-9:
            w.box("mullion", x - 0.05, x + 0.05, y0, y1, 0.9, 2.3, material="frame_mat", collide=False)
            x += 1.5
    for k in range(int(length // 6) + 1):
        x = 3.0 + 6.0 * k
        if x < length:
            w.box("light", x - 0.6, x + 0.6, width / 2 - 0.15, width / 2 + 0.15, height - 0.08, height,
                  material="fixture_mat", collide=False)
    for k in range(int(length // 12)):
        x = 6.0 + 12.0 * k
        for y0, y1 in ((0.0, 0.45), (width - 0.45, width)):
            w.box("bench", x - 0.9, x + 0.9, y0, y1, 0.0, 0.45, material="fixture_mat")
    route = [(2.0, 2.0), (218.0, 2.0)]
    w.cones_along(route, spacing=3.0, offset=1.0)
    points = [w.control_point("CP1", 0.0, 2.0, 1.5), w.control_point("CP2", length, 2.0, 1.5),
              w.control_point("CP3", 60.0, 0.0, 0.5), w.control_point("CP4", 160.0, width, 0.5)]
    stations = [{"name": "TS1", "x": 1.0, "y": 1.0, "z": 1.6},
                {"name": "TS2", "x": 110.0, "y": 1.0, "z": 1.6},
                {"name": "TS3", "x": 219.0, "y": 3.0, "z": 1.6}]
    return w, points, stations, [("L0", 0.2, "floorplan")], 0.0


def main():
    for build in (building_parking, underground_parking, flyover):
        world, points, stations, levels, slope = build()
        out = ROOT / world.name
        out.mkdir(exist_ok=True)
        (out / "world.xml").write_text(world.xml())
        write_survey(out / "survey.yaml",
                     f"Surveyed control points (sites of the same name in world.xml) and total-station\n"
                     f"setups of {world.name}, in the world frame (m).", points, stations)
        write_levels(out / "levels.yaml", levels)
        geoms = len(world.surfaces) + len(world.structure) + len(world.scenery)
        print(f"{world.name}: {geoms} geoms, steepest ramp {slope:.1f} degrees")


if __name__ == "__main__":
    main()
