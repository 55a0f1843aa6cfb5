"""Views per second of the C++ GI path (`nusselt irradiance`) on built-in scenes, at every view
resolution and both coverage modes, reported as Markdown for BENCHMARKS.md (bench_report.py).

    .venv/bin/python -m nusselt_harness.bench_irradiance [--scenes cornell furnace] [--stride K] [--no-lod]

Each row is one run of `nusselt irradiance SCENE --res R --coverage C` (emitters only: one pass
over every point); views/s is the pass's point count over its GPU time (GL timestamp queries),
so start-up, scene building and file output are not in it. One run, one machine: compare rows
with each other, not with other runs.
"""
from __future__ import annotations

import argparse
import re
import subprocess
import tempfile
from pathlib import Path

from . import bench_report
from .layout import VIEW_RESOLUTIONS
from .paths import REPO_ROOT

ROW = re.compile(r"^\| 0 \| [^|]+ \| ([0-9.]+) \| ([0-9]+) \| ([0-9.]+) \| ([0-9.]+) \|", re.M)
HEAD = re.compile(r"^(\S+): (\d+) points \((\d+) rendered\), (\d+) finest-level triangles", re.M)


def run(binary: Path, scene: str, res: int, coverage: str, extra: list[str]) -> tuple[int, int, int, float, float, float]:
    with tempfile.TemporaryDirectory() as tmp:
        out = subprocess.run([str(binary), "irradiance", scene, "--res", str(res), "--coverage", coverage,
                              "--out", str(Path(tmp) / "e.npy"), *extra], capture_output=True, text=True, check=True,
                             timeout=3600).stdout
    head, row = HEAD.search(out), ROW.search(out)
    return (int(head.group(2)), int(head.group(3)), int(head.group(4)), float(row.group(2)), float(row.group(3)),
            float(row.group(4)))


def measure(args) -> dict:
    extra = ["--stride", str(args.stride)] if args.stride > 1 else []
    scenes = []
    for scene in args.scenes:
        rows = []
        for lod in ([True, False] if args.no_lod else [True]):
            for coverage in ("point", "area"):
                for res in VIEW_RESOLUTIONS:
                    points, rendered, triangles, views, visited, rasterized = run(
                        args.bin, scene, res, coverage, extra + ([] if lod else ["--no-lod"]))
                    rows.append({"coverage": coverage, "lod": lod, "res": res, "points": points, "rendered": rendered,
                                 "triangles": triangles, "views_per_s": views, "visited": visited,
                                 "rasterized": rasterized})
        scenes.append({"scene": scene, "rows": rows})
    return {"options": extra, "scenes": scenes, "machine": bench_report.machine()}


def report(m: dict) -> str:
    parts = []
    for s in m["scenes"]:
        rows = [[r["coverage"], "on" if r["lod"] else "off", r["res"], f"{r['points']} ({r['rendered']})",
                 r["triangles"], f"{r['views_per_s']:,.0f}", f"{r['visited']:.0f}", f"{r['rasterized']:.0f}"]
                for r in s["rows"]]
        parts.append(f"`nusselt irradiance {s['scene']} {' '.join(m['options'])}`:\n\n"
                     + bench_report.table(["coverage", "LOD", "R", "points (rendered)", "finest triangles", "views/s",
                                           "visited per view", "rasterized per view"], rows))
    return "\n\n".join(parts)


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--scenes", nargs="+", default=["cornell"])
    parser.add_argument("--stride", type=int, default=1, help="render every K-th point (a probe of a large scene)")
    parser.add_argument("--no-lod", action="store_true", help="also run every row with LOD off")
    parser.add_argument("--bin", type=Path, default=REPO_ROOT / "build" / "bin" / "nusselt")
    bench_report.run(parser, measure, report, argv)


if __name__ == "__main__":
    main()
