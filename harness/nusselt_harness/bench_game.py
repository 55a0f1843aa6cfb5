"""The game's frame time and full-refresh latency (`nusselt game --headless`).

    PYTHONPATH=harness .venv/bin/python -m nusselt_harness.bench_game                 # valley, 640 x 360
    PYTHONPATH=harness .venv/bin/python -m nusselt_harness.bench_game --budgets 256 1024

Per budget, one run: the warm start lights every needed point (frame 0), the sun holds still,
and at frame 1 its clock jumps by 30 s (3 % of the valley's day, about 11 degrees of sun). The
full-refresh latency is the number of frames, and their summed wall time, until every needed
point in the view frustum has been relit since the jump (the stats column visible_pending reaches
0). Frame time is the wall time of a frame's work (scheduling, the queued views, resolving, the
display and reading the counters back), its mean over the frames after the jump. Prints a
Markdown table for BENCHMARKS.md.
"""
from __future__ import annotations

import argparse
import csv
import math
import os
import subprocess
import tempfile
from pathlib import Path

from .paths import REPO_ROOT


def run(nusselt: Path, scene: str, budget: int, resolution: int, width: int, height: int, step_s: float):
    with tempfile.TemporaryDirectory() as tmp:
        out = Path(tmp)
        # Enough frames to relight every needed point twice over.
        probe = subprocess.run([str(nusselt), "game", scene, "--headless", "--frames", "1", "--out", str(out),
                                "--res", str(resolution), "--width", "64", "--height", "36", "--no-warm-start",
                                "--budget", "0"], capture_output=True, text=True, check=True)
        with open(out / "stats.csv", newline="") as f:
            needed = int(next(csv.DictReader(f))["needed"])
        frames = 2 * math.ceil(needed / budget) + 4
        done = subprocess.run([str(nusselt), "game", scene, "--headless", "--frames", str(frames), "--out", str(out),
                               "--res", str(resolution), "--width", str(width), "--height", str(height),
                               "--budget", str(budget), "--time-speed", "0", "--step-at", "1", "--step", str(step_s)],
                              capture_output=True, text=True)
        if done.returncode != 0:
            raise SystemExit(done.stdout + done.stderr)
        del probe
        with open(out / "stats.csv", newline="") as f:
            rows = list(csv.DictReader(f))
    after = rows[1:]
    refreshed = next((i for i, r in enumerate(after) if int(r["visible_pending"]) == 0), None)
    if refreshed is None:
        raise SystemExit(f"budget {budget}: not refreshed within {frames} frames")
    latency_frames = refreshed + 1  # the jump's own frame counts
    latency_s = sum(float(r["cpu_ms"]) for r in after[:latency_frames]) / 1000
    frame_ms = sum(float(r["cpu_ms"]) for r in after) / len(after)
    kernel_ms = sum(float(r["kernel_ms"]) for r in after) / len(after)
    display_ms = sum(float(r["display_ms"]) for r in after) / len(after)
    return {"budget": budget, "warm_views": int(rows[0]["views"]), "warm_s": float(rows[0]["cpu_ms"]) / 1000,
            "visible": int(after[0]["visible"]), "needed": int(after[0]["needed"]), "frame_ms": frame_ms,
            "kernel_ms": kernel_ms, "display_ms": display_ms, "latency_frames": latency_frames, "latency_s": latency_s,
            "views_per_s": budget / (frame_ms / 1000)}


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--scene", default="valley")
    parser.add_argument("--budgets", type=int, nargs="+", default=[256, 1024])
    parser.add_argument("--res", type=int, default=16)
    parser.add_argument("--width", type=int, default=640)
    parser.add_argument("--height", type=int, default=360)
    parser.add_argument("--step", type=float, default=30.0, help="seconds the sun's clock jumps")
    parser.add_argument("--bin", type=Path, default=REPO_ROOT / "build" / "bin" / "nusselt")
    args = parser.parse_args()
    results = [run(args.bin, args.scene, b, args.res, args.width, args.height, args.step) for b in args.budgets]
    print(f"{args.scene}, {args.width} x {args.height}, views at {args.res} x {args.res}, {os.cpu_count()} cores")
    print()
    print("| budget (views/frame) | needed points | of them visible | warm start | frame time | of it: kernel (GPU) | "
          "display (GPU) | views/s | full refresh after a sun jump |")
    print("|---|---|---|---|---|---|---|---|---|")
    for r in results:
        print(f"| {r['budget']} | {r['needed']:,} | {r['visible']:,} | {r['warm_views']:,} views, {r['warm_s']:.1f} s | "
              f"{r['frame_ms']:.0f} ms | {r['kernel_ms']:.0f} ms | {r['display_ms']:.1f} ms | {r['views_per_s']:.0f} | "
              f"{r['latency_frames']} frames, {r['latency_s']:.1f} s |")


if __name__ == "__main__":
    main()
