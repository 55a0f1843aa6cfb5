"""Views per second on the engine's own scenes at every view resolution: the source write-up's
first version (the same views one at a time through the GL pipeline, raster_baseline.py) next
to the compute kernel point-sampled and area-weighted (with LOD, and its tables read as the engine
reads them: buffer textures, NU_TEXEL_TABLES), in one run, as Markdown.

    .venv/bin/python -m nusselt_harness.bench_scenes [--scenes cornell valley] [--views 256]

Each scene is flattened by the engine (`nusselt scene flatten`); the same evenly spaced points
are rendered by every method; a row's time covers upload, rendering and read-back, best of
`--repeats`. Irradiance is compared too: the mean relative difference of each method from the
area-weighted kernel over the rendered points that receive light.
"""
from __future__ import annotations

import argparse
import tempfile
import time
from pathlib import Path

import numpy as np

from . import bench_report
from .flat_scene import flatten_with_engine
from .gl import create_context
from .hemisphere import HemisphereKernel
from .layout import VIEW_RESOLUTIONS
from .paths import REPO_ROOT
from .raster_baseline import RasterBaseline


def timed(fn, repeats):
    best, result = np.inf, None
    for _ in range(repeats):
        start = time.perf_counter()
        result = fn()
        best = min(best, time.perf_counter() - start)
    return best, result


def measure(args) -> dict:
    ctx = create_context()
    scenes = []
    for name in args.scenes:
        with tempfile.TemporaryDirectory() as tmp:
            flat = flatten_with_engine(args.bin, name, Path(tmp) / "flat")
        views = np.linspace(0, len(flat.points) - 1, min(args.views, len(flat.points))).astype(np.uint32)
        radiance = flat.emission()
        by_radiance = not args.static_patches
        if args.bounces:
            light = HemisphereKernel(ctx, 32, "area")
            for _ in range(args.bounces):
                radiance = light.run_flat(flat, radiance, radiance_refinement=by_radiance).radiance
            light.release()
        rows = []
        for res in VIEW_RESOLUTIONS:
            raster = RasterBaseline(ctx, res)
            texels = not args.storage_tables
            point = HemisphereKernel(ctx, res, "point", texel_tables=texels)
            area = HemisphereKernel(ctx, res, "area", texel_tables=texels)
            # Warm every method up (compile) before any is timed, the kernels first: llvmpipe builds a
            # compute shader's code at its first dispatch, and a kernel first dispatched after the GL
            # pipeline had drawn ran at about half its rate for the rest of the process (cornell at
            # R = 8 and 32, storage buffers or textures; BENCHMARKS.md, "The harness on the engine's
            # table reads").
            for kernel in (point, area):
                kernel.run_flat(flat, radiance, views[:4], radiance_refinement=by_radiance)
            raster.run_flat(flat, radiance, views[:4])
            t_raster, e_raster = timed(lambda: raster.run_flat(flat, radiance, views), args.repeats)
            t_point, r_point = timed(lambda: point.run_flat(flat, radiance, views, radiance_refinement=by_radiance),
                                     args.repeats)
            t_area, r_area = timed(lambda: area.run_flat(flat, radiance, views, radiance_refinement=by_radiance),
                                   args.repeats)
            reference = r_area.irradiance[views, 0]
            lit = reference > 1e-6 * max(reference.max(), 1e-30)

            def rel(e):
                return np.abs(e[lit] - reference[lit]).mean() / reference[lit].mean() if lit.any() else 0.0

            rows.append({"res": res, "raster_views_per_s": len(views) / t_raster,
                         "point_views_per_s": len(views) / t_point, "area_views_per_s": len(views) / t_area,
                         "raster_vs_area": rel(e_raster[:, 0]), "point_vs_area": rel(r_point.irradiance[views, 0])})
            for k in (raster, point, area):
                k.release()
        scenes.append({"scene": name, "points": len(flat.points), "finest_triangles": len(flat.finest_triangles()),
                       "views": len(views), "rows": rows})
    return {"bounces": args.bounces, "static_patches": args.static_patches, "storage_tables": args.storage_tables,
            "machine": bench_report.machine(ctx), "scenes": scenes}


def report(m: dict) -> str:
    parts = [bench_report.machine_line(m["machine"])]
    for s in m["scenes"]:
        rows = [[r["res"], f"{r['raster_views_per_s']:,.0f}", f"{r['point_views_per_s']:,.0f}",
                 f"{r['area_views_per_s']:,.0f}", f"{r['raster_vs_area'] * 100:.1f} %",
                 f"{r['point_vs_area'] * 100:.1f} %"] for r in s["rows"]]
        parts.append(f"`{s['scene']}`: {s['points']:,} points, {s['finest_triangles']:,} finest-level triangles, "
                     f"{s['views']} views rendered, reading the radiance after {m['bounces']} bounces (R = 32), flat "
                     f"patches refined by {'their cells' if m['static_patches'] else 'radiance'}, the kernel's tables "
                     f"read as {'storage buffers' if m['storage_tables'] else 'buffer textures'}.\n\n"
                     + bench_report.table(["R", "raster views/s", "point views/s", "area views/s", "raster vs area",
                                           "point vs area"], rows))
    return "\n\n".join(parts)


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--scenes", nargs="+", default=["cornell", "valley"])
    parser.add_argument("--views", type=int, default=256, help="points rendered per scene")
    parser.add_argument("--repeats", type=int, default=2)
    parser.add_argument("--bounces", type=int, default=0,
                        help="the views read the radiance after this many bounces (0: the emission), so that flat "
                             "patches refine by lit walls")
    parser.add_argument("--static-patches", action="store_true",
                        help="flat patches refine by their cells' size alone (nusselt irradiance --static-patches)")
    parser.add_argument("--storage-tables", action="store_true",
                        help="the kernel reads its tables as storage buffers (NU_TEXEL_TABLES = 0), not as the engine does")
    parser.add_argument("--bin", type=Path, default=REPO_ROOT / "build" / "bin" / "nusselt")
    bench_report.run(parser, measure, report, argv)


if __name__ == "__main__":
    main()
