"""What display levels of detail would draw: the triangles of a cut of the valley's LOD levels
seen from the game's camera, against the finest level's that the display draws today.

    PYTHONPATH=harness .venv/bin/python -m nusselt_harness.bench_display_lod [--scene valley]

A triangle with children is refined where the camera is nearer than its geometric error (a
sixteenth of its stored refinement distance, GpuChildRange in shaders/gpu_layout.h) times the
pixels per radian of a 1280 x 720 frame with the camera's vertical field of view, over the error
allowed in pixels; the distance is a lower bound (centroid distance less the circumradius), so a
cut never draws a triangle coarser than allowed. The lighting levels' cut (refined nearer than
the stored distance, 16 x the error: a pixel of an R = 32 view) is printed beside it. Measurement
only: it decides whether display levels of detail would pay (BENCHMARKS.md, "The game").
"""
import argparse
import math
import tempfile
from pathlib import Path

import numpy as np

from .flat_scene import flatten_with_engine
from .paths import REPO_ROOT

# The game's first camera of the built-in valley (engine/scene/builtin_scenes.cpp).
CAMERAS = {"valley": ((-600.0, 60.0, 0.0), 60.0)}


def cut_size(flat, roots, refine) -> int:
    """Triangles drawn by the cut from `roots` that refines where `refine` (per triangle) holds."""
    stack, drawn = list(roots), 0
    children = flat.children
    while stack:
        i = stack.pop()
        if children["count"][i] > 0 and refine[i]:
            stack.extend(range(int(children["first"][i]), int(children["first"][i] + children["count"][i])))
        else:
            drawn += 1
    return drawn


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--scene", default="valley", choices=sorted(CAMERAS))
    parser.add_argument("--height", type=int, default=720, help="frame height in pixels")
    args = parser.parse_args()
    with tempfile.TemporaryDirectory() as tmp:
        flat = flatten_with_engine(REPO_ROOT / "build" / "bin" / "nusselt", args.scene, Path(tmp) / "flat")
    eye, fov = CAMERAS[args.scene]
    p = flat.points["position"].astype(np.float64)
    a, b, c = (p[flat.triangles[k]] for k in "abc")
    centre = (a + b + c) / 3
    radius = np.max([np.linalg.norm(v - centre, axis=1) for v in (a, b, c)], axis=0)
    distance = np.maximum(np.linalg.norm(centre - np.array(eye), axis=1) - radius, 0.0)
    threshold = flat.children["distance_threshold"].astype(np.float64)
    error = threshold / 16.0
    focal = 0.5 * args.height / math.tan(math.radians(fov / 2))  # pixels per radian at the centre
    roots = [t for inst in flat.instances for t in range(
        int(flat.levels[inst["first_level"]]["first_triangle"]),
        int(flat.levels[inst["first_level"]]["first_triangle"] + flat.levels[inst["first_level"]]["triangle_count"]))]
    finest = len(flat.finest_triangles())
    print(f"{args.scene}, camera at {eye}, {args.height} px high, {fov:g} degrees")
    print()
    print("| cut | triangles drawn | of the finest level's |")
    print("|---|---|---|")
    print(f"| finest level (the display today) | {finest:,} | 100 % |")
    for px in (1, 2, 4):
        n = cut_size(flat, roots, distance < error * focal / px)
        print(f"| geometric error at most {px} px | {n:,} | {100 * n / finest:.0f} % |")
    n = cut_size(flat, roots, distance < threshold)
    print(f"| the lighting levels (a pixel of an R = 32 view) | {n:,} | {100 * n / finest:.1f} % |")


if __name__ == "__main__":
    main()
