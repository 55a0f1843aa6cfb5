"""What the valley's foliage cards show on each side, lit by the sun alone (B = 0, R = 32): every
tenth card vertex and its back rendered by the kernel, and for each side the share that sends out
no light, under the two-sided model (L_side = albedo / pi * (E_this_side + transmission *
E_other_side)) and under the one-sided model it replaced (front albedo / pi * E_front, back
transmission times the front), both computed from the same views.

    PYTHONPATH=harness .venv/bin/python -m nusselt_harness.bench_cards [--every 10]
"""
import argparse
import tempfile
from pathlib import Path

import numpy as np

from . import bench_report
from .flat_scene import flatten_with_engine
from .gl import create_context
from .hemisphere import HemisphereKernel
from .layout import CONSTANTS
from .paths import REPO_ROOT


def measure(args) -> dict:
    with tempfile.TemporaryDirectory() as tmp:
        flat = flatten_with_engine(REPO_ROOT / "build" / "bin" / "nusselt", "valley", Path(tmp) / "flat")
    fronts = np.flatnonzero(flat.points["flags"] == CONSTANTS["NU_SIDE_FRONT"]).astype(np.uint32)
    sample = fronts[::args.every]
    kernel = HemisphereKernel(create_context(), 32)
    result = kernel.run_flat(flat, flat.emission(), views=sample)  # renders their backs too
    kernel.release()
    material = flat.materials[flat.points["material"][sample]]
    albedo, transmission = material["albedo"][:, 1], material["param"]
    e_front, e_back = result.irradiance[sample, 1], result.irradiance[sample + 1, 1]
    sides = {
        "one-sided front": albedo * e_front / np.pi,
        "one-sided back": transmission * albedo * e_front / np.pi,
        "two-sided front": result.radiance[sample, 1],
        "two-sided back": result.radiance[sample + 1, 1],
    }
    dark = (sides["two-sided front"] == 0) & (sides["two-sided back"] == 0)
    return {"sampled": len(sample), "cards": len(fronts), "machine": bench_report.machine(),
            "sides": [{"side": name, "unlit": np.mean(radiance == 0), "median": np.median(radiance)}
                      for name, radiance in sides.items()],
            "dark_both": np.mean(dark), "unlit_both": np.mean((e_front == 0) & (e_back == 0))}


def report(m: dict) -> str:
    rows = [[s["side"], f"{s['unlit'] * 100:.1f} %", f"{s['median']:.3g}"] for s in m["sides"]]
    return (f"{m['sampled']} of the valley's {m['cards']} card vertices (green channel)\n"
            + bench_report.table(["side", "sends out no light", "median L"], rows)
            + f"\ntwo-sided, dark on both sides: {m['dark_both'] * 100:.1f} %; no light reaching either side: "
              f"{m['unlit_both'] * 100:.1f} %")


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--every", type=int, default=10, help="render every n-th card vertex (and its back)")
    bench_report.run(parser, measure, report, argv)


if __name__ == "__main__":
    main()
