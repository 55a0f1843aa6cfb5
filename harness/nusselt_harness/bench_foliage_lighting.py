"""Where the valley's foliage takes its light from its stand-ins (the foliage generator's
lighting_angle): the points the game must light, its warm start, and what that costs in accuracy.

    PYTHONPATH=harness .venv/bin/python -m nusselt_harness.bench_foliage_lighting [--angles 0 0.15 0.25 0.4]

The valley is exported as a scene file (`nusselt scene export`) and written once per angle with
the foliage's lighting_angle set; each runs the headless game's warm start (frame 0: every needed point lit
once, from the sun alone) with the sun held and a fixed exposure. The reference is angle 0 with
`--lod-scale 4`: every card lit at its own corners (and the terrain on finer levels). Per angle:
needed points, the warm start's GI time, the frame's mean |difference| from the reference's (of
255, the largest channel), and over the cards' points (both sides) the mean absolute radiance
error over the reference's mean radiance, and their mean radiance over the reference's (frame 0
is the sun's direct light alone: a card side that faces away from it and sees no lit ground is
black, so per point the error is large wherever a card takes another's light). Reports a
Markdown table for BENCHMARKS.md (bench_report.py: --save, --report).
"""
from __future__ import annotations

import argparse
import csv
import json
import subprocess
import tempfile
from pathlib import Path

import numpy as np
from PIL import Image

from . import bench_report
from .flat_scene import flatten_with_engine
from .paths import REPO_ROOT

EXPOSURE = "0.0127"  # the valley's auto exposure at its first frame


def warm_start(nusselt: Path, scene: Path, out: Path, lod_scale: float) -> dict:
    done = subprocess.run([str(nusselt), "game", str(scene), "--headless", "--frames", "1", "--out", str(out),
                           "--time-speed", "0", "--blend", "0", "--exposure", EXPOSURE, "--points",
                           "--lod-scale", str(lod_scale)], capture_output=True, text=True)
    if done.returncode != 0:
        raise SystemExit(done.stdout + done.stderr)
    with open(out / "stats.csv", newline="") as f:
        row = next(csv.DictReader(f))
    image = np.asarray(Image.open(out / "frame_0000.png").convert("RGB")).astype(np.int32)
    radiance = np.load(out / "points_0000.npy")[:, 9:12]  # L, columns x y z nx ny nz E L
    return {"needed": int(row["needed"]), "gi_s": (float(row["schedule_ms"]) + float(row["kernel_ms"])) / 1000,
            "image": image, "radiance": radiance}


def measure(args) -> dict:
    nusselt = REPO_ROOT / "build" / "bin" / "nusselt"
    with tempfile.TemporaryDirectory() as tmp:
        tmp = Path(tmp)
        subprocess.run([str(nusselt), "scene", "export", "valley", str(tmp / "valley.json")], check=True,
                       capture_output=True)
        flat = flatten_with_engine(nusselt, "valley", tmp / "flat")
        # The cards' points: the corners of the foliage's finest level, and their backs.
        foliage = next(i for i in flat.instances if i["name"] == "foliage")
        finest = flat.levels[foliage["first_level"] + foliage["level_count"] - 1]
        corners = flat.triangles[finest["first_triangle"]:finest["first_triangle"] + finest["triangle_count"]]
        fronts = np.unique(np.concatenate([corners["a"], corners["b"], corners["c"]]))
        cards = np.concatenate([fronts, fronts + 1])

        def scene_with(angle: float) -> Path:
            scene = json.loads((tmp / "valley.json").read_text())
            next(m for m in scene["meshes"] if m["name"] == "foliage")["params"]["lighting_angle"] = angle
            path = tmp / f"valley_{angle}.json"
            path.write_text(json.dumps(scene))
            return path

        reference = warm_start(nusselt, scene_with(0.0), tmp / "reference", 4.0)
        ref_cards = reference["radiance"][cards]
        rows = []
        for angle in args.angles:
            run = warm_start(nusselt, scene_with(angle), tmp / f"angle_{angle}", 1.0)
            card = run["radiance"][cards]
            rows.append({"angle": angle, "needed": run["needed"], "gi_s": run["gi_s"],
                         "frame_diff": np.abs(run["image"] - reference["image"]).max(axis=2).mean(),
                         "cards_mae": np.abs(card - ref_cards).mean() / ref_cards.mean(),
                         "cards_mean": card.mean() / ref_cards.mean()})
    return {"reference": {"needed": reference["needed"], "gi_s": reference["gi_s"]}, "rows": rows,
            "machine": bench_report.machine()}


def report(m: dict) -> str:
    ref = m["reference"]
    rows = [[f"{r['angle']:g}", f"{r['needed']:,}", f"{r['gi_s']:.1f}", f"{r['frame_diff']:.2f}",
             f"{r['cards_mae'] * 100:.1f} %", f"{r['cards_mean']:.3f}"] for r in m["rows"]]
    return (f"reference (angle 0, --lod-scale 4): {ref['needed']} needed, warm start {ref['gi_s']:.1f} s\n"
            + bench_report.table(["lighting angle", "needed points", "warm start GI s", "frame: mean abs diff (of 255)",
                                  "cards: MAE / mean L", "cards: mean L / reference"], rows))


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--angles", type=float, nargs="+", default=[0.0, 0.15, 0.25, 0.4])
    bench_report.run(parser, measure, report, argv)


if __name__ == "__main__":
    main()
