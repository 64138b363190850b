#!/usr/bin/env python3
"""Writes the MJCF of large_loop: one indoor floor whose single loop is 1.2 km of long,
self-similar corridors, the case where 2D pose-graph SLAM fails in real buildings.

Six wings, corridors of 180 m, run east-west 10 m apart; U-turns at alternate ends join them
into one serpentine, and a return corridor along the west side brings the route back to where
it started. Every wing has the same door recesses and the same junctions at the same x, every
U-turn the same shape, so a drifted estimate finds look-alike places everywhere; the route
passes each real place once, and only its last metres come back to the start. The geometry is
generated from the numbers below. Re-run after changing one, then regenerate the floor plan
(`slamsim floorplan large_loop`) and commit both: tests check the floor plan against the MJCF.

Conventions shared with the other worlds (see worlds/generate_parking_worlds.py):
- the floor plane (contype 1) sits in <worldbody>; walls and doors (contype 2) in one static
  body, `structure`, so contact pruning keeps the rollers away from them; the ceiling, out of
  reach, sits in `scenery` without contacts;
- few geoms: MuJoCo 2.2.2's broad phase handles every static geom on every step, so a wall is
  one long box between openings; a door recess is a gap in a wall's inner layer in front of a
  backing layer that runs on uninterrupted, so a door costs one geom;
- axis-aligned faces lie on the 5 cm grid of the floor plan.
"""
import pathlib

ROOT = pathlib.Path(__file__).resolve().parent

# Corridors: 2.5 m between the walls (an office or hospital corridor; a person passes the
# 0.3 m robot on its centre line with room to spare). Walls are 0.3 m: an inner layer of 0.2 m,
# whose gaps are the door recesses (0.2 m deep, the lidar's only cue along a corridor between
# junctions), in front of a 0.1 m backing layer.
HALF_WIDTH = 1.25
INNER = 0.2
BACKING = 0.1
WALL = INNER + BACKING
HEIGHT = 2.6  # walls, up to the ceiling
# Six wings 10 m apart (centre lines y = 0, 10, ... 50): 6 x 180 m of corridor, as long as the
# straight corridors where real loops drift most, and with the U-turns and the return corridor
# a loop of 1.2 km. Between two wings 7.5 m lie from wall face to wall face; so close, the
# building stays 195 x 60 m and its floor plan 4.7 M cells of 5 cm.
WINGS = 6
PITCH = 10.0
LENGTH = 180.0  # x of the U-turns' centre lines: 0 (west) and 180 (east)
# The return corridor runs north-south at x = -8 from the first wing to the last, which run on
# west to meet it; its walls stand 4.9 m from those of the west U-turns, room for its junctions.
RETURN_X = -8.0
# Along every corridor the same 30 m bay repeats: a door at 7.5 m, a junction at 15 m, a door
# at 22.5 m, on both sides, so a feature passes every 7.5 or 15 m and the pattern every 30 m.
BAY = 30.0
DOORS = (7.5, 22.5)
JUNCTIONS = (15.0,)
DOOR_HALF = 0.5  # 1 m doors
# A junction is a side corridor 2 m wide with 0.2 m walls. Between two wings it crosses to the
# next wing and is closed halfway by a fire door (0.1 m); on an outer side it is a stub as deep
# as that half, closed the same way: all junctions look alike.
JUNCTION_HALF = 1.0
SIDE_WALL = 0.2
FIRE_DOOR = 0.1
STUB_DEPTH = (PITCH - 2 * HALF_WIDTH) / 2 - FIRE_DOOR / 2  # 3.7 m from the corridor's face
CLEARANCE = 0.5  # m a door or junction keeps from a corridor's end or another opening

MATERIALS = """  <asset>
    <texture name="floor_tex" type="2d" builtin="checker" rgb1="0.5 0.5 0.52" rgb2="0.46 0.46 0.48" width="256" height="256"/>
    <material name="floor_mat" texture="floor_tex" texrepeat="200 60"/>
    <material name="wall_mat" rgba="0.85 0.85 0.8 1"/>
    <material name="door_mat" rgba="0.5 0.35 0.2 1"/>
    <material name="ceiling_mat" rgba="0.9 0.9 0.9 1"/>
  </asset>
"""


def f(*values):
    return " ".join(f"{v:.6g}" for v in values)


def bays(lo, hi, offsets):
    """Positions offset + k * BAY inside (lo, hi), k any integer."""
    out = []
    k = int((lo // BAY) - 1)
    while k * BAY <= hi:
        out += [k * BAY + o for o in offsets if lo < k * BAY + o < hi]
        k += 1
    return sorted(out)


def clear_of(intervals, lo, hi):
    return all(hi + CLEARANCE <= a or lo - CLEARANCE >= b for a, b in intervals)


def openings(free_lo, free_hi, passages):
    """The junctions (centres), the cuts through both layers (passages and junctions) and the
    doors of a corridor side whose free span is (free_lo, free_hi): the bay pattern, less what
    would come within CLEARANCE of an end or of a passage."""

    def fits(a, b, cuts):
        return free_lo + CLEARANCE <= a and b <= free_hi - CLEARANCE and clear_of(cuts, a, b)

    reach = JUNCTION_HALF + SIDE_WALL
    junctions = [x for x in bays(free_lo, free_hi, JUNCTIONS) if fits(x - reach, x + reach, passages)]
    cuts = passages + [(x - JUNCTION_HALF, x + JUNCTION_HALF) for x in junctions]
    doors = [(x - DOOR_HALF, x + DOOR_HALF) for x in bays(free_lo, free_hi, DOORS)
             if fits(x - DOOR_HALF, x + DOOR_HALF, cuts)]
    return junctions, cuts, doors


class World:
    """Accumulates the geoms: the floor in <worldbody>, walls in structure, the ceiling in
    scenery."""

    def __init__(self):
        self.structure = []
        self.scenery = []
        self.counts = {}
        self.min_x = self.min_y = float("inf")
        self.max_x = self.max_y = -float("inf")

    def _name(self, kind):
        n = self.counts.get(kind, 0)
        self.counts[kind] = n + 1
        return f"{kind}_{n}"

    def box(self, kind, x0, x1, y0, y1, z0=0.0, z1=HEIGHT, material="wall_mat", collide=True):
        x0, x1, y0, y1 = min(x0, x1), max(x0, x1), min(y0, y1), max(y0, y1)
        geom = (f'      <geom name="{self._name(kind)}" type="box" pos="{f((x0 + x1) / 2, (y0 + y1) / 2, (z0 + z1) / 2)}" '
                f'size="{f((x1 - x0) / 2, (y1 - y0) / 2, (z1 - z0) / 2)}" material="{material}" ')
        if collide:
            self.structure.append(geom + 'contype="2" conaffinity="2"/>')
            self.min_x, self.max_x = min(self.min_x, x0), max(self.max_x, x1)
            self.min_y, self.max_y = min(self.min_y, y0), max(self.max_y, y1)
        else:
            self.scenery.append(geom + 'contype="0" conaffinity="0"/>')

    def wall(self, axis, face, outward, lo, hi, passages=(), doors=()):
        """A wall whose corridor-side face lies at `face` (y for axis "x", x for axis "y"),
        growing `outward` (+1 or -1), along the corridor from lo to hi. Passages (junctions, the
        corridors that join) cut through both layers; doors only through the inner one. A piece
        at an end no longer than the wall is thick is left out: the crossing wall covers it."""

        def pieces(cuts):
            out, start = [], lo
            for a, b in sorted(cuts):
                out.append((start, a))
                start = b
            out.append((start, hi))
            return [(a, b) for a, b in out
                    if b - a > 1e-9 and not ((a == lo or b == hi) and b - a <= WALL + 1e-9)]

        def emit(kind, a, b, d0, d1):
            if axis == "x":
                self.box(kind, a, b, face + outward * d0, face + outward * d1)
            else:
                self.box(kind, face + outward * d0, face + outward * d1, a, b)

        if not doors:
            for a, b in pieces(passages):
                emit("wall", a, b, 0.0, WALL)
            return
        for a, b in pieces(list(passages) + list(doors)):
            emit("wall", a, b, 0.0, INNER)
        for a, b in pieces(passages):
            emit("backing", a, b, INNER, WALL)

    def junction(self, axis, at, face, depth, outward):
        """A side corridor leaving a corridor's face at `at`, closed by a fire door `depth` m
        from the face (its walls reach the door's far side)."""
        for side in (-1, 1):
            a, b = at + side * JUNCTION_HALF, at + side * (JUNCTION_HALF + SIDE_WALL)
            if axis == "x":
                self.box("junction_wall", a, b, face, face + outward * (depth + FIRE_DOOR))
            else:
                self.box("junction_wall", face, face + outward * (depth + FIRE_DOOR), a, b)
        d0, d1 = face + outward * depth, face + outward * (depth + FIRE_DOOR)
        if axis == "x":
            self.box("fire_door", at - JUNCTION_HALF, at + JUNCTION_HALF, d0, d1, material="door_mat")
        else:
            self.box("fire_door", d0, d1, at - JUNCTION_HALF, at + JUNCTION_HALF, material="door_mat")

    def crossing(self, at, y0, y1):
        """A side corridor from the face at y0 to the next wing's face at y1, closed halfway
        by a fire door: two walls and the door."""
        for side in (-1, 1):
            a, b = at + side * JUNCTION_HALF, at + side * (JUNCTION_HALF + SIDE_WALL)
            self.box("junction_wall", a, b, y0, y1)
        mid = (y0 + y1) / 2
        self.box("fire_door", at - JUNCTION_HALF, at + JUNCTION_HALF, mid - FIRE_DOOR / 2,
                 mid + FIRE_DOOR / 2, material="door_mat")

    def xml(self):
        cx, cy = (self.min_x + self.max_x) / 2, (self.min_y + self.max_y) / 2
        hx, hy = (self.max_x - self.min_x) / 2, (self.max_y - self.min_y) / 2
        lines = ["<!-- Large loop: one floor of six 180 m corridors 2.5 m wide, 10 m apart, joined into a",
                 "     serpentine by U-turns at alternate ends and closed by a 50 m return corridor: a 1.2 km",
                 "     loop whose only closure is its end. The same door recesses (every 30 m at 7.5 and 22.5 m)",
                 "     and junctions (at 15 m, side corridors closed by fire doors) repeat in every corridor.",
                 "     Generated by worlds/generate_large_loop.py; edit the script, not this file. -->",
                 '<mujoco model="large_loop">', MATERIALS.rstrip("\n"),
                 f'  <statistic extent="{2 * max(hx, hy):g}" center="{f(cx, cy, HEIGHT / 2)}"/>',
                 "  <worldbody>",
                 f'    <light name="sun" pos="{f(cx, cy, HEIGHT + 8)}" dir="0 0 -1" directional="true" diffuse="0.7 0.7 0.7"/>',
                 f'    <geom name="floor" type="plane" pos="{f(cx, cy, 0)}" size="{f(hx + 1, hy + 1, 0.1)}" '
                 'material="floor_mat" contype="1" conaffinity="1" condim="3" friction="1 0.005 0.0001"/>',
                 '    <!-- Everything the robot does not drive on: one static body (contact pruning). -->',
                 '    <body name="structure">']
        lines += self.structure
        lines += ["    </body>", '    <!-- Seen by rays and cameras, never touched: no contacts. -->',
                  '    <body name="scenery">']
        lines += self.scenery
        lines += ["    </body>", "  </worldbody>", "</mujoco>", ""]
        return "\n".join(lines)


def large_loop():
    w = World()
    ends = {}  # wing -> (west end, east end) of its centre line
    for k in range(WINGS):
        outer = k in (0, WINGS - 1)
        ends[k] = (RETURN_X if outer else 0.0, LENGTH)
    # U-turn k joins wing k to wing k + 1: east of even wings, west of odd ones.
    turns = {k: (LENGTH if k % 2 == 0 else 0.0) for k in range(WINGS - 1)}
    crossings = {}  # wing -> x of the junctions that cross to the next wing

    for k in range(WINGS):
        y = k * PITCH
        west, east = ends[k]
        lo, hi = west - HALF_WIDTH, east + HALF_WIDTH
        for side in (-1, 1):  # south, north
            face = y + side * HALF_WIDTH
            passages = []
            # The U-turn or return corridor that leaves on this side.
            neighbour = k + side
            if 0 <= neighbour < WINGS:
                x = turns[min(k, neighbour)]
                passages.append((x - HALF_WIDTH, x + HALF_WIDTH))
            if (k == 0 and side == 1) or (k == WINGS - 1 and side == -1):
                passages.append((RETURN_X - HALF_WIDTH, RETURN_X + HALF_WIDTH))
            junctions, cuts, doors = openings(lo, hi, passages)
            w.wall("x", face, side, lo, hi, cuts, doors)
            # A junction towards the next wing crosses to it, its fire door halfway: built
            # once, from the southern wing. Outer sides get stubs as deep as half a crossing.
            if side == 1 and k + 1 < WINGS:
                crossings[k] = junctions
                for x in junctions:
                    w.crossing(x, face, (k + 1) * PITCH - HALF_WIDTH)
            elif side == -1 and k > 0:
                assert junctions == crossings[k - 1], (k, junctions, crossings[k - 1])
            else:
                for x in junctions:
                    w.junction("x", x, face, STUB_DEPTH, side)

    # The U-turns: the outer wall is whole; the inner one opens where the wings join.
    for k, x in turns.items():
        y0, y1 = k * PITCH, (k + 1) * PITCH
        lo, hi = y0 - HALF_WIDTH - WALL, y1 + HALF_WIDTH + WALL
        out = 1 if x == LENGTH else -1
        w.wall("y", x + out * HALF_WIDTH, out, lo, hi)
        w.wall("y", x - out * HALF_WIDTH, -out, lo, hi,
               [(y0 - HALF_WIDTH, y0 + HALF_WIDTH), (y1 - HALF_WIDTH, y1 + HALF_WIDTH)])

    # The return corridor: doors and junctions on both sides; east, the first and last wings
    # join it.
    y0, y1 = 0.0, (WINGS - 1) * PITCH
    lo, hi = y0 - HALF_WIDTH - WALL, y1 + HALF_WIDTH + WALL
    for side in (-1, 1):  # west, east
        face = RETURN_X + side * HALF_WIDTH
        passages = [(y0 - HALF_WIDTH, y0 + HALF_WIDTH), (y1 - HALF_WIDTH, y1 + HALF_WIDTH)] if side == 1 else []
        junctions, cuts, doors = openings(y0 + HALF_WIDTH, y1 - HALF_WIDTH, passages)
        w.wall("y", face, side, lo, hi, cuts, doors)
        for y in junctions:
            w.junction("y", y, face, STUB_DEPTH, side)

    w.box("ceiling", w.min_x, w.max_x, w.min_y, w.max_y, HEIGHT, HEIGHT + 0.2,
          material="ceiling_mat", collide=False)
    return w


def route_length():
    """The scenario's loop (scenarios/large_loop.yaml): east along wing 0 from x = 10, the
    serpentine through every wing, south along the return corridor, east to the start."""
    start = (10.0, 0.0)
    points = [start]
    for k in range(WINGS):
        x_end = LENGTH if k % 2 == 0 else 0.0
        if k == WINGS - 1:
            x_end = RETURN_X
        points.append((x_end, k * PITCH))
        if k + 1 < WINGS:
            points.append((x_end, (k + 1) * PITCH))
    points += [(RETURN_X, 0.0), start]
    return sum(abs(bx - ax) + abs(by - ay) for (ax, ay), (bx, by) in zip(points, points[1:])), points


def main():
    world = large_loop()
    out = ROOT / "large_loop"
    out.mkdir(exist_ok=True)
    (out / "world.xml").write_text(world.xml())
    length, points = route_length()
    geoms = 1 + len(world.structure) + len(world.scenery)
    print(f"large_loop: {geoms} geoms ({len(world.structure)} walls and doors), "
          f"{world.max_x - world.min_x:.2f} x {world.max_y - world.min_y:.2f} m, "
          f"route {length:.0f} m: {points[1:-1]}")


if __name__ == "__main__":
    main()
