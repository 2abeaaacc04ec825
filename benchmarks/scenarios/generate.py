#!/usr/bin/env python3
"""Writes the benchmark scenario suite (scene files as docs/formats.md describes them) into this folder.
Run it again after changing it; the files it writes are committed."""
import math
import random

SX = [0.336, 0.280, 0.230, 0.280, 0.230, 0.175, 0.230, 0.175, 0.124]
SY = [-0.230, -0.280, -0.336, -0.175, -0.230, -0.280, -0.125, -0.175, -0.230]
SPAWN = (0.200, 0.200)
ORDER = [1, 0, 2, 3, 5, 4, 6, 8, 7]  # a game's order in which every square stays reachable


def piece(name, x, y):
    return f"  - {{ name: {name}, shape: cylinder, radius: 0.0185, height: 0.030, position: [{x:.4f}, {y:.4f}] }}\n"


def write(name, comment, objects, request):
    with open(f"{name}.yaml", "w") as out:
        out.write(f"# {comment}\nobjects:\n" + "".join(objects) + request)


def move(target):
    x, y = target
    return f"request: {{ type: move_to, object: next, target: [{x:.4f}, {y:.4f}], rest: settle, time_limit: 30 }}\n"


for s in range(9):
    write(f"square{s}", f"From the spawn point to square {s} of an empty board.", [piece("next", *SPAWN)], move((SX[s], SY[s])))

placed = []
for k, s in enumerate(ORDER):
    write(f"game_move{k + 1}", f"Move {k + 1} of a full game: to square {s}, reaching around the {k} pieces already placed.",
          placed + [piece("next", *SPAWN)], move((SX[s], SY[s])))
    placed.append(piece(f"placed{k}", SX[s], SY[s]))
write("game_sweep", "The end of a full game: sweep the nine pieces off the board.", placed,
      "request: { type: sweep, sweep_start: 1.5708, sweep_angle: -3.1416, time_limit: 30 }\n")

# Crowded: six pieces on the board, the next goes between them.
for name, filled, target in [("crowded_centre", [0, 1, 2, 3, 5, 6], 4), ("crowded_side", [1, 0, 2, 4, 6, 8], 3)]:
    write(name, f"A crowded board: squares {filled} taken, the next piece goes to square {target}.",
          [piece(f"placed{i}", SX[i], SY[i]) for i in filled] + [piece("next", *SPAWN)], move((SX[target], SY[target])))

# Clutter: K pieces scattered where the arm does not need to go (behind the base and beyond
# reach), so the problem stays the same while the collision checks grow with K.
rng = random.Random(7)
for k in (1, 4, 16, 64):
    objects, points = [], []
    while len(objects) < k:
        r, a = rng.uniform(0.55, 0.95), rng.uniform(-math.pi, math.pi)
        x, y = r * math.cos(a), r * math.sin(a)
        if abs(x) > 0.98 or abs(y) > 0.98 or any(math.hypot(x - px, y - py) < 0.045 for px, py in points):
            continue
        points.append((x, y))
        objects.append(piece(f"clutter{len(objects)}", x, y))
    write(f"clutter{k:02d}", f"Random clutter of {k} pieces out of the arm's way; the next piece goes to the centre square.",
          objects + [piece("next", *SPAWN)], move((SX[4], SY[4])))
