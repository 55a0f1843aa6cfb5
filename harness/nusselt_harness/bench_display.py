"""The display's levels of detail against the finest levels drawn whole (`nusselt game --headless`).

    PYTHONPATH=harness .venv/bin/python -m nusselt_harness.bench_display                 # valley, 640x360 and 1280x720
    PYTHONPATH=harness .venv/bin/python -m nusselt_harness.bench_display --sizes 1920x1080 --repeats 1

Per frame size and --display-error (0: every finest level whole; then the cut within that many
pixels, render/display_lod.h), runs of the game from its first camera, alternated --repeats
times; per run the medians over frames 2 to the last of the display's GPU time, the triangles it
drew (a skirt's two included), the CPU time of its cut and the frame's wall time. Reports a
Markdown table for BENCHMARKS.md (bench_report.py: --save, --report).
"""
from __future__ import annotations

import argparse
import csv
import statistics
import subprocess
import tempfile
from pathlib import Path

from . import bench_report
from .paths import REPO_ROOT


def run(nusselt: Path, scene: str, width: int, height: int, error: float, frames: int) -> dict[str, float]:
    with tempfile.TemporaryDirectory() as tmp:
        done = subprocess.run([str(nusselt), "game", scene, "--headless", "--frames", str(frames), "--out", tmp,
                               "--width", str(width), "--height", str(height), "--display-error", str(error)],
                              capture_output=True, text=True)
        if done.returncode != 0:
            raise SystemExit(done.stdout + done.stderr)
        with open(Path(tmp) / "stats.csv", newline="") as f:
            rows = list(csv.DictReader(f))[2:]  # frame 0 is the warm start, 1 the first timed display
    return {key: statistics.median(float(r[key]) for r in rows)
            for key in ("display_ms", "display_triangles", "display_cut_ms", "cpu_ms")}


def measure(args) -> dict:
    if args.frames < 3:
        raise SystemExit("--frames must be at least 3 (frames 0 and 1 are not measured)")
    results: dict[tuple[str, float], list[dict[str, float]]] = {}
    for _ in range(args.repeats):
        for size in args.sizes:
            width, height = (int(v) for v in size.split("x"))
            for error in args.errors:
                results.setdefault((size, error), []).append(run(args.nusselt, args.scene, width, height, error,
                                                                 args.frames))
    return {"scene": args.scene, "frames": args.frames, "repeats": args.repeats, "machine": bench_report.machine(),
            "rows": [{"size": size, "error": error, "runs": runs} for (size, error), runs in results.items()]}


def report(m: dict) -> str:
    rows = []
    for row in m["rows"]:
        def cell(key, fmt, runs=row["runs"]):
            return ", ".join(format(r[key], fmt) for r in runs)
        label = "finest levels whole" if row["error"] == 0 else f"{row['error']:g} px"
        rows.append([row["size"], label, cell("display_triangles", ",.0f"), cell("display_ms", ".1f"),
                     cell("display_cut_ms", ".2f"), cell("cpu_ms", ".0f")])
    return (f"{m['scene']}, frames 2-{m['frames'] - 1}, medians per run, {m['repeats']} alternated run(s); "
            f"{bench_report.machine_line(m['machine'])}\n\n"
            + bench_report.table(["frame", "display error", "triangles drawn", "display GPU ms", "cut CPU ms",
                                  "frame ms"], rows))


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--scene", default="valley")
    parser.add_argument("--sizes", nargs="+", default=["640x360", "1280x720"], help="frame sizes, WIDTHxHEIGHT")
    parser.add_argument("--errors", nargs="+", type=float, default=[0.0, 1.0], help="--display-error values")
    parser.add_argument("--frames", type=int, default=12)
    parser.add_argument("--repeats", type=int, default=2)
    parser.add_argument("--nusselt", type=Path, default=REPO_ROOT / "build" / "bin" / "nusselt")
    bench_report.run(parser, measure, report, argv)


if __name__ == "__main__":
    main()
