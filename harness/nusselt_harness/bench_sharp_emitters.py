"""Emitters shaded below the pixel lattice (NU_SHARP_EMITTERS) on and off: error and time per R.

    .venv/bin/python -m nusselt_harness.bench_sharp_emitters   (run with harness/ on PYTHONPATH)

Two measurements, both in one run on one context so that the times compare:
- the partial-occlusion scenes of bench_kernel (a receiver under two emitting disks and a dozen
  black blockers, the same 24 scenes), against a 256 x 256 float64 ray cast; and the same scenes
  lit as bounce light is: the disks' radiance given as the pass's input, their material not
  emitting (what the variant leaves to the pixel lattice);
- the Cornell box without bounces (direct light only, where emitter visibility is all there is),
  against `nusselt reference --mode consistent` at 16,384 rays per point, every point a view;
  the kernel's time per view through the harness (upload, dispatch, read-back).
Reports Markdown for BENCHMARKS.md (bench_report.py: --save, --report).
"""
from __future__ import annotations

import argparse
import dataclasses
import tempfile
from pathlib import Path

import numpy as np

from . import bench_kernel, bench_report
from .bench_accuracy import flatten_with_engine, kernel_solve, run_reference, scores, timed
from .gl import create_context
from .hemisphere import SHARP_EMITTER_RESOLUTIONS, HemisphereKernel
from .layout import VIEW_RESOLUTIONS
from .paths import REPO_ROOT


def bounce_errors(kernel, scenes, references):
    """bench_kernel.occluded_errors with the disks as reflectors of the same radiance: the
    radiance of the pass's input, no emitting material (so the view shades them per pixel)."""
    got = []
    for s, point in scenes:
        radiance = s.emission()
        dark = dataclasses.replace(s, materials=[dataclasses.replace(m, emission=(0.0, 0.0, 0.0)) for m in s.materials])
        got.append(kernel.run(dark, radiance, views=[point]).irradiance[point, 0])
    return (np.array(got) - references) / references


def measure(args) -> dict:
    ctx = create_context()
    # The same scenes as bench_kernel's partial-occlusion table (its generator, its seeds).
    rng = np.random.default_rng(20261213)
    rng.integers(2**32)
    occluded_rng = np.random.default_rng(rng.integers(2**32))
    occluded = [bench_kernel.occluded_scene(occluded_rng) for _ in range(24)]
    references = bench_kernel.occluded_references(occluded, 256)

    with tempfile.TemporaryDirectory() as tmp:
        tmp = Path(tmp)
        flat = flatten_with_engine(args.bin, "cornell", tmp / "cornell_flat")
        views = np.arange(len(flat.points), dtype=np.uint32)
        _, table = run_reference(args.bin, "cornell", "consistent", 0, 16384, 1, tmp / "c.npy")
        cornell_ref = table[views, 6:9]

    rows = []
    for res in VIEW_RESOLUTIONS:
        for sharp in (False, True):
            kernel = HemisphereKernel(ctx, res, "area", sharp_emitters=sharp)
            errors = np.abs(bench_kernel.occluded_errors(kernel, occluded, references))
            bounce = np.abs(bounce_errors(kernel, occluded, references))
            kernel_solve(kernel, flat, views[:2], 0)  # compile and warm up
            seconds, (e, _) = timed(lambda: kernel_solve(kernel, flat, views, 0))
            rows.append({"res": res, "sharp": sharp, "sharp_built": res in SHARP_EMITTER_RESOLUTIONS,
                         "occluded_mean": errors.mean(), "occluded_max": errors.max(), "bounce_mean": bounce.mean(),
                         "cornell_mean": scores(e, cornell_ref)["mean"], "seconds_per_view": seconds / len(views)})
            kernel.release()
    return {"machine": bench_report.machine(ctx), "rows": rows}


def report(m: dict) -> str:
    rows = []
    for r in m["rows"]:
        note = "on" if r["sharp"] else "off"
        if r["sharp"] and not r["sharp_built"]:
            note = f"on (none at R = {r['res']}: shared memory)"
        rows.append([r["res"], note, f"{r['occluded_mean'] * 100:.2f} %", f"{r['occluded_max'] * 100:.2f} %",
                     f"{r['bounce_mean'] * 100:.2f} %", f"{r['cornell_mean'] * 100:.2f} %",
                     f"{r['seconds_per_view'] * 1e3:.3f}"])
    return (bench_report.machine_line(m["machine"]) + "\n\n"
            + bench_report.table(["R", "sharp emitters", "partial occlusion: mean abs", "max abs",
                                  "the same as bounce light: mean abs", "Cornell B = 0: mean", "ms per view"], rows))


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--bin", type=Path, default=REPO_ROOT / "build" / "bin" / "nusselt")
    bench_report.run(parser, measure, report, argv)


if __name__ == "__main__":
    main()
