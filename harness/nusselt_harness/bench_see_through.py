"""What drawing see-through materials costs, in one run: the valley's probe views (every 1000th
point, R = 32) with its atmosphere shell and clouds drawn by the NU_TRANSMITTANCE variant, against
the same views with those triangles left out of the walk and the plain variant (what the kernel
did before they were blended). Best of three, alternating.

    .venv/bin/python -m nusselt_harness.bench_see_through
"""
import argparse
import tempfile
import time
from pathlib import Path

import numpy as np

from . import bench_report
from .flat_scene import flatten_with_engine
from .gl import create_context
from .hemisphere import DEFAULT_ORIGIN_OFFSET, HemisphereKernel
from .layout import CONSTANTS
from .paths import REPO_ROOT


def measure(args) -> dict:
    ctx = create_context()
    with tempfile.TemporaryDirectory() as tmp:
        flat = flatten_with_engine(REPO_ROOT / "build" / "bin" / "nusselt", "valley", Path(tmp) / "flat")
    views = np.arange(0, len(flat.points), 1000, dtype=np.uint32)
    see = flat.materials["kind"] >= CONSTANTS["NU_MATERIAL_TRANSPARENT"]
    roots, see_through = flat.lod_roots(True)
    opaque_roots = roots[see_through:]  # the see-through instances' roots come first
    plain = flat.materials.copy()
    plain["kind"][see] = CONSTANTS["NU_MATERIAL_DIFFUSE"]
    modes = []
    for mode in ("area", "point"):
        k = HemisphereKernel(ctx, 32, mode)

        def run(materials, r):
            return k.run_tables(flat.points, flat.triangles, materials, flat.emission(), views, flat.background,
                                DEFAULT_ORIGIN_OFFSET, 4096, flat.nudges, flat.children, flat.levels, r,
                                see_through if len(r) == len(roots) else 0, flat.nodes)

        run(flat.materials, roots)  # compile both variants
        run(plain, opaque_roots)
        best = {}
        for _ in range(3):
            for label, materials, r in (("drawn", flat.materials, roots), ("left out", plain, opaque_roots)):
                start = time.perf_counter()
                run(materials, r)
                best[label] = max(best.get(label, 0), len(views) / (time.perf_counter() - start))
        k.release()
        modes.append({"mode": mode, "drawn_views_per_s": best["drawn"], "left_out_views_per_s": best["left out"]})
    return {"views": len(views), "modes": modes, "machine": bench_report.machine(ctx)}


def report(m: dict) -> str:
    return "\n".join(f"{r['mode']}: {r['drawn_views_per_s']:.0f} views/s with see-through drawn, "
                     f"{r['left_out_views_per_s']:.0f} left out "
                     f"({r['drawn_views_per_s'] / r['left_out_views_per_s']:.2f}x)" for r in m["modes"])


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    bench_report.run(parser, measure, report, argv)


if __name__ == "__main__":
    main()
