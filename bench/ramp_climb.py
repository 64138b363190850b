#!/usr/bin/env python3
"""Steepest ramp the Mecanum robot climbs: for each slope, a world of a floor, a 6 m ramp
and a deck at its top (built with worlds/generate_parking_worlds.py's primitives), and a
straight route from the floor to 4 m onto the deck at 0.5 m/s. Prints per slope whether the
route completed in 40 s and the highest base height. docs/ROBOT.md records the figures.
Usage: bench/ramp_climb.py [build/bin/slamsim]
"""
import json
import math
import pathlib
import subprocess
import sys
import tempfile

ROOT = pathlib.Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT / "worlds"))
import generate_parking_worlds as worlds  # noqa: E402


def main():
    binary = pathlib.Path(sys.argv[1] if len(sys.argv) > 1 else ROOT / "build/bin/slamsim").resolve()
    with tempfile.TemporaryDirectory() as tmp:
        root = pathlib.Path(tmp)
        (root / "worlds/ramp").mkdir(parents=True)
        (root / "scenarios").mkdir()
        (root / "robots").symlink_to(ROOT / "robots")
        print("| slope | grade | route completed | highest base z (m) | deck (m) |")
        print("|---|---|---|---|---|")
        for degrees in (6.8, 10, 15, 18, 20, 21, 22, 24):
            world = worlds.World("ramp", "ramp climbing test", 20, (5, 0, 1))
            world.floor(8, 0, 10, 3)
            rise = 6 * math.tan(math.radians(degrees))
            world.ramp(2, 8, -1.5, 1.5, 0.0, rise)
            world.slab(8, 16, -1.5, 1.5, rise)
            (root / "worlds/ramp/world.xml").write_text(world.xml())
            (root / "scenarios/ramp.yaml").write_text(
                "name: ramp\nworld: ramp\nduration: 40\nstart: {x: 0.5, y: 0.0, yaw: 0.0}\n"
                "route: {waypoints: [[12.0, 0.0]], closed: false, speed: 0.5}\n")
            out = root / f"out_{degrees}"
            subprocess.run([str(binary), "run", str(root / "scenarios/ramp.yaml"), "--out", str(out)],
                           env={"SLAMSIM_ROOT": str(root), "PATH": "/usr/bin:/bin"},
                           capture_output=True, check=False)
            metrics = json.loads((out / "metrics.json").read_text())
            top = max(float(line.split()[3]) for line in (out / "gt.tum").read_text().splitlines())
            print(f"| {degrees:g}° | {100 * math.tan(math.radians(degrees)):.0f} % | "
                  f"{'yes' if metrics['route']['completed'] else 'no'} | {top:.2f} | {rise:.2f} |")


if __name__ == "__main__":
    main()
