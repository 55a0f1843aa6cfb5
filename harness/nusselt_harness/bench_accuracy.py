"""Run time against error: the accuracy-speed benchmark that every change to the kernel is judged by.

    .venv/bin/python -m nusselt_harness.bench_accuracy            # full run, rewrites BENCHMARKS.md's section and docs/bench/
    .venv/bin/python -m nusselt_harness.bench_accuracy --quick    # under 2 minutes, into --out (a test runs it)

For `cornell`, `valley` (probed at every 1000th point) and the analytic `half_occluded_disk`, every
method renders the same points and is scored against two Monte Carlo references from
`nusselt reference` (docs/reference.md): the consistent one (the kernel's own vertex-radiance
model, so its error is the rasterizer's) and the physical one (path tracing, so its error is the
whole method's). Methods:
- the compute kernel, area-weighted and point-sampled, at R = 8 ... 64 (exact spherical raster),
  and area-weighted with the emitters shaded below the pixel lattice (`--sharp-emitters`) up to
  R = 32;
- the source write-up's linear-edge projection through the GL pipeline, one view at a time
  (raster_baseline.py: straight chords instead of great-circle arcs, no clipping at the horizon);
- a hemicube through the GL pipeline (hemicube.py: five perspective faces per view, per-pixel
  cosine weights), the classic alternative;
- the kernel with LOD thresholds scaled by 0.25, 1 and 4 (valley), and with B bounces (cornell);
- Monte Carlo ray tracing of the same points with the CPU reference at a few ray counts, the
  baseline for "equal time" and "equal error".
Scores, per point and channel over the points the reference sees lit: mean relative error, RMSE
(over the mean irradiance), 95th percentile and maximum relative error. Times are wall-clock
seconds per view on this machine (llvmpipe for the GPU methods, both cores for the CPU ones),
upload and read-back included; compare them within one run only.
"""
from __future__ import annotations

import argparse
import dataclasses
import os
import platform
import subprocess
import sys
import tempfile
import time
from pathlib import Path

import numpy as np

from . import accuracy_report, bench_report
from .flat_scene import flatten_with_engine
from .gl import create_context
from .bench_kernel import make_kernel
from .hemisphere import SHARP_EMITTER_RESOLUTIONS
from .paths import REPO_ROOT
from .hemicube import Hemicube
from .layout import VIEW_RESOLUTIONS
from .raster_baseline import RasterBaseline


@dataclasses.dataclass
class Row:
    scene: str
    method: str
    setting: str
    bounces: int
    seconds_per_view: float
    triangles_per_view: tuple | None  # (rasterized, LOD queue overflows) per view, kernel rows
    consistent: dict
    physical: dict | None
    mc_equal_time: float | None = None  # MC's mean relative error at this row's time per view
    mc_equal_error: float | None = None  # MC's time per view at this row's mean relative error


def scores(e: np.ndarray, ref: np.ndarray) -> dict:
    """Errors of irradiance e against ref (points x 3) over the points the reference sees lit."""
    lit = ref.max(axis=1) > 1e-3 * max(float(ref.max()), 1e-30)
    e, ref = e[lit].astype(np.float64), ref[lit].astype(np.float64)
    rel = np.abs(e - ref) / np.maximum(ref, 1e-30)
    return {"mean": float(rel.mean()), "rmse": float(np.sqrt(((e - ref) ** 2).mean()) / ref.mean()),
            "p95": float(np.percentile(rel, 95)), "max": float(rel.max()), "points": int(lit.sum())}


def run_reference(binary: Path, scene: str, mode: str, bounces: int, spp: int, stride: int, out: Path, seed: int = 1):
    start = time.perf_counter()
    subprocess.run([str(binary), "reference", scene, "--mode", mode, "--bounces", str(bounces), "--spp", str(spp),
                    "--stride", str(stride), "--seed", str(seed), "--out", str(out)],
                   check=True, capture_output=True, timeout=3600)
    return time.perf_counter() - start, np.load(out)


def kernel_solve(kernel, flat, views, bounces, lod=True):
    """E at `views` after `bounces` Jacobi bounces (every point is rendered when bounces > 0)."""
    radiance = flat.emission()
    stats = None
    for _ in range(bounces + 1):
        result = kernel.run_flat(flat, radiance, views=None if bounces > 0 else views, lod=lod)
        radiance, stats = result.radiance, result.stats
    return result.irradiance[views], (float(stats["triangles_rasterized"].mean()), float(stats["queue_overflows"].mean()))


def baseline_solve(baseline, flat, views, bounces):
    radiance = flat.emission()
    albedo = flat.materials["albedo"][flat.points["material"]]
    everything = np.arange(len(flat.points))
    for _ in range(bounces + 1):
        e = baseline.run_flat(flat, radiance, everything if bounces > 0 else views)
        if bounces > 0:
            radiance = flat.emission() + albedo * e / np.pi
    return e[views] if bounces > 0 else e


def timed(fn):
    start = time.perf_counter()
    value = fn()
    return time.perf_counter() - start, value


def interpolate_log(xs, ys, x):
    """y at x on the log-log polyline through (xs, ys); None outside the measured range (no
    extrapolation: the tables say so instead of guessing)."""
    lx, ly = np.log(np.asarray(xs)), np.log(np.asarray(ys))
    order = np.argsort(lx)
    lx, ly = lx[order], ly[order]
    t = np.log(x)
    if t < lx[0] or t > lx[-1]:
        return None
    return float(np.exp(np.interp(t, lx, ly)))


KERNEL_LABELS = {"area": "kernel, area-weighted", "point": "kernel, point-sampled",
                 "sharp": "kernel, area-weighted, sharp emitters"}


def kernel_modes(res: int) -> tuple[str, ...]:
    """The kernel variants measured at R = res (bench_kernel.make_kernel's names): the sharp
    emitters (`--sharp-emitters`) exist at SHARP_EMITTER_RESOLUTIONS."""
    return ("area", "sharp", "point") if res in SHARP_EMITTER_RESOLUTIONS else ("area", "point")


def measure(args) -> dict:
    """The whole sweep, with a progress bar on stderr: rows and references as plain data."""
    from tqdm import tqdm
    start = time.perf_counter()
    with tqdm(total=1, file=sys.stderr, mininterval=1.0, ncols=100) as progress:
        rows, extra = benchmark(args, progress)
    extra |= {"seconds": time.perf_counter() - start, "cores": os.cpu_count(), "machine": platform.machine(),
              "quick": args.quick, "rows": [dataclasses.asdict(r) for r in rows]}
    return extra


def benchmark(args, progress) -> tuple[list[Row], dict]:
    ctx = create_context()
    quick = args.quick
    resolutions = (16, 32) if quick else VIEW_RESOLUTIONS
    plan = [("half_occluded_disk", 1, (0,)), ("cornell", 1, (0,) if quick else (0, 2))]
    if not quick:
        plan.append(("valley", 1000, (0,)))
    spp_ref = 1024 if quick else 16384
    mc_spp = (16, 64) if quick else (16, 64, 256, 1024, 4096)
    rows, extra = [], {"references": [], "renderer": ctx.info["GL_RENDERER"], "gl": ctx.info["GL_VERSION"]}
    kernel_runs = sum(len(kernel_modes(res)) for res in resolutions)
    progress.total = sum(len(bounce_list) * (1 + kernel_runs + 2 * (1 if scene == "valley" else len(resolutions))
                                             + (2 if scene == "valley" else 0) + len(mc_spp))
                         for scene, _, bounce_list in plan)
    progress.refresh()
    kernels = {}

    def kernel(res, mode):
        if (res, mode) not in kernels:
            kernels[res, mode] = make_kernel(ctx, res, mode)
        return kernels[res, mode]

    with tempfile.TemporaryDirectory() as tmp:
        tmp = Path(tmp)
        for scene, stride, bounce_list in plan:
            flat = flatten_with_engine(args.bin, scene, tmp / f"{scene}_flat")
            views = np.arange(0, len(flat.points), stride, dtype=np.uint32)
            for bounces in bounce_list:
                progress.set_description(f"{scene} B={bounces}: references")
                ref_spp = spp_ref if scene != "valley" else spp_ref // 4
                t_c, consistent = run_reference(args.bin, scene, "consistent", bounces, ref_spp, stride, tmp / "c.npy")
                t_p, physical = run_reference(args.bin, scene, "physical", bounces, ref_spp, stride, tmp / "p.npy", seed=2)
                e_c, e_p = consistent[views, 6:9], physical[views, 6:9]
                se = consistent[views, 12:15]
                lit = e_c.max(axis=1) > 1e-3 * e_c.max()
                extra["references"].append((scene, bounces, ref_spp, len(views), t_c, t_p,
                                            float(np.median(se[lit] / np.maximum(e_c[lit], 1e-30))),
                                            scores(e_p, e_c)["mean"]))
                progress.update()
                scene_rows = []

                def add(method, setting, seconds, tris, e):
                    row = Row(scene, method, setting, bounces, seconds / len(views), tris, scores(e, e_c), scores(e, e_p))
                    rows.append(row)
                    scene_rows.append(row)

                for res in resolutions:
                    for mode in kernel_modes(res):
                        progress.set_description(f"{scene} B={bounces}: kernel {mode} R={res}")
                        k = kernel(res, mode)
                        kernel_solve(k, flat, views[:2], 0)  # warm up
                        seconds, (e, tris) = timed(lambda: kernel_solve(k, flat, views, bounces))
                        add(KERNEL_LABELS[mode], f"R = {res}", seconds, tris, e)
                        progress.update()
                    if scene != "valley" or res == 32:
                        for label, make in (("write-up's linear-edge projection, GL pipeline", RasterBaseline),
                                            ("hemicube, GL pipeline", Hemicube)):
                            progress.set_description(f"{scene} B={bounces}: {label.split(',')[0]} R={res}")
                            baseline = make(ctx, res)
                            baseline.run_flat(flat, flat.emission(), views[:2])
                            seconds, e = timed(lambda: baseline_solve(baseline, flat, views, bounces))
                            baseline.release()
                            add(label, f"R = {res}" if make is RasterBaseline else f"5 faces of R = {res}", seconds, None, e)
                            progress.update()
                if scene == "valley":
                    for scale in (0.25, 4.0):
                        progress.set_description(f"{scene}: LOD x{scale}")
                        # The walk refines by each triangle's own distance (GpuChildRange).
                        original = flat.children["distance_threshold"].copy()
                        flat.children["distance_threshold"] = original * scale
                        seconds, (e, tris) = timed(lambda: kernel_solve(kernel(32, "area"), flat, views, bounces))
                        flat.children["distance_threshold"] = original
                        add("kernel, area-weighted", f"R = 32, LOD thresholds x {scale:g}", seconds, tris, e)
                        progress.update()
                # Monte Carlo at a few ray counts: its error against the references, its time.
                mc = []
                for spp in mc_spp:
                    progress.set_description(f"{scene} B={bounces}: Monte Carlo {spp} rays")
                    seconds, table = run_reference(args.bin, scene, "consistent", bounces, spp, stride, tmp / "mc.npy", seed=3)
                    add("Monte Carlo (CPU reference)", f"{spp} rays per point and pass", seconds, None, table[views, 6:9])
                    mc.append(scene_rows[-1])
                    progress.update()
                for row in scene_rows:
                    if row.method.startswith("Monte Carlo"):
                        continue
                    row.mc_equal_time = interpolate_log([m.seconds_per_view for m in mc], [m.consistent["mean"] for m in mc],
                                                        row.seconds_per_view)
                    row.mc_equal_error = interpolate_log([m.consistent["mean"] for m in mc], [m.seconds_per_view for m in mc],
                                                         row.consistent["mean"])
                if scene == "cornell" and bounces == 0:
                    area32 = [r for r in scene_rows if r.method == "kernel, area-weighted" and r.setting == "R = 32"][0]
                    k = kernel(32, "area")
                    e, _ = kernel_solve(k, flat, views, 0)
                    extra["cornell_error"] = {
                        "positions": flat.points["position"][views],
                        "error": np.abs(e - e_c).max(axis=1) / np.maximum(e_c.max(axis=1), 1e-30),
                        "lit": e_c.max(axis=1) > 1e-3 * e_c.max(), "mean": area32.consistent["mean"]}
    for k in kernels.values():
        k.release()
    return rows, extra


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--quick", action="store_true", help="a reduced sweep (under 2 minutes), for the test")
    parser.add_argument("--bin", type=Path, default=REPO_ROOT / "build" / "bin" / "nusselt")
    parser.add_argument("--out", type=Path, default=None,
                        help="folder for the report and plots (default: BENCHMARKS.md's section and docs/bench/; "
                             "--quick defaults to build/bench-quick/)")
    bench_report.add_options(parser)
    args = parser.parse_args(argv)
    measured = bench_report.measurement(args, measure)
    print(accuracy_report.write(measured, args.out))


if __name__ == "__main__":
    main()
