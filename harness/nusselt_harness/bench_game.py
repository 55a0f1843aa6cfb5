"""The game's frame time and full-refresh latency (`nusselt game --headless`).

    PYTHONPATH=harness .venv/bin/python -m nusselt_harness.bench_game                 # valley, 640 x 360, budget 256
    PYTHONPATH=harness .venv/bin/python -m nusselt_harness.bench_game --budgets 256 1024
    PYTHONPATH=harness .venv/bin/python -m nusselt_harness.bench_game --game-option=--budget-ms=300

Per budget, one run: the warm start lights every needed point (frame 0), the sun holds still,
and at frame 1 its clock jumps by 30 s (3 % of the valley's day, about 11 degrees of sun). The
full-refresh latency is the number of frames, and their summed wall time, until every needed
point in the view frustum has been relit since the jump (the stats column visible_pending reaches
0), also given for half and 90 % of them: the scheduler takes points by priority, so the last,
least important visible points (far, small) may wait up to the staleness bound (--max-wait,
60 frames here). Frame time is the wall time of a frame's work (scheduling, the queued views, resolving, the
display and reading the counters back), its mean over the frames after the jump; views/s are the
views those frames rendered (the overdue ones beyond the budget included) over their wall time.
Reports a Markdown table for BENCHMARKS.md (bench_report.py: --save, --report).
"""
from __future__ import annotations

import argparse
import csv
import math
import subprocess
import tempfile
from pathlib import Path

from . import bench_report
from .paths import REPO_ROOT


def run(nusselt: Path, scene: str, budget: int, resolution: int, width: int, height: int, step_s: float,
        max_wait: int, game_options: list[str]):
    with tempfile.TemporaryDirectory() as tmp:
        out = Path(tmp)
        # Enough frames to relight every needed point, and for the last to reach the bound.
        probe = subprocess.run([str(nusselt), "game", scene, "--headless", "--frames", "1", "--out", str(out),
                                "--res", str(resolution), "--width", "64", "--height", "36", "--no-warm-start",
                                "--budget", "0"], capture_output=True, text=True, check=True)
        with open(out / "stats.csv", newline="") as f:
            needed = int(next(csv.DictReader(f))["needed"])
        frames = math.ceil(needed / budget) + max_wait + 4  # the staleness bound guarantees a full refresh
        done = subprocess.run([str(nusselt), "game", scene, "--headless", "--frames", str(frames), "--out", str(out),
                               "--res", str(resolution), "--width", str(width), "--height", str(height),
                               "--budget", str(budget), "--max-wait", str(max_wait), "--time-speed", "0",
                               "--step-at", "1", "--step", str(step_s), *game_options],
                              capture_output=True, text=True)
        if done.returncode != 0:
            raise SystemExit(done.stdout + done.stderr)
        del probe
        with open(out / "stats.csv", newline="") as f:
            rows = list(csv.DictReader(f))
    after = rows[1:]
    visible = int(after[0]["visible"])

    def latency(share):
        """Frames (the jump's own included) and their wall time until `share` of the visible are relit."""
        done = next((i for i, r in enumerate(after) if int(r["visible_pending"]) <= (1 - share) * visible), None)
        if done is None:  # a time budget (--budget-ms) may hold points past the staleness bound
            return None
        return done + 1, sum(float(r["cpu_ms"]) for r in after[:done + 1]) / 1000
    frame_ms = sum(float(r["cpu_ms"]) for r in after) / len(after)
    # llvmpipe's timestamps land the kernel's time in the schedule or the kernel interval from
    # frame to frame (the indirect dispatch waits on the passes before it): their sum is reliable.
    gi_ms = sum(float(r["schedule_ms"]) + float(r["kernel_ms"]) + float(r["resolve_ms"]) for r in after) / len(after)
    display_ms = sum(float(r["display_ms"]) for r in after) / len(after)
    return {"budget": budget, "warm_views": int(rows[0]["views"]), "warm_s": float(rows[0]["cpu_ms"]) / 1000,
            "visible": int(after[0]["visible"]), "needed": int(after[0]["needed"]), "frame_ms": frame_ms,
            "gi_ms": gi_ms, "display_ms": display_ms, "latency": [latency(s) for s in (0.5, 0.9, 1.0)],
            "views_per_s": sum(int(r["views"]) for r in after) / (frame_ms * len(after) / 1000), "max_wait": max_wait,
            "frames": len(after)}


def measure(args) -> dict:
    return {"scene": args.scene, "width": args.width, "height": args.height, "res": args.res,
            "game_options": args.game_option, "machine": bench_report.machine(),
            "runs": [run(args.bin, args.scene, b, args.res, args.width, args.height, args.step, args.max_wait,
                         args.game_option) for b in args.budgets]}


def report(m: dict) -> str:
    rows = []
    for r in m["runs"]:
        lat = [f"{x[0]} frames, {x[1]:.1f} s" if x else f"not within {r['frames']} frames" for x in r["latency"]]
        rows.append([r["budget"], f"{r['needed']:,}", f"{r['visible']:,}",
                     f"{r['warm_views']:,} views, {r['warm_s']:.1f} s", f"{r['frame_ms']:.0f} ms",
                     f"{r['gi_ms']:.0f} ms", f"{r['display_ms']:.1f} ms", f"{r['views_per_s']:.0f}", lat[0], lat[1],
                     f"{lat[2]} ({r['max_wait']} frames)"])
    options = f", {' '.join(m['game_options'])}" if m["game_options"] else ""
    return (f"{m['scene']}, {m['width']} x {m['height']}, views at {m['res']} x {m['res']}, "
            f"{m['machine']['cores']} cores{options}\n\n"
            + bench_report.table(["budget (views/frame)", "needed points", "of them visible", "warm start",
                                  "frame time", "of it: GI passes (GPU)", "display (GPU)", "views/s",
                                  "50 % of the visible relit after a sun jump", "90 %", "all (staleness bound)"],
                                 rows))


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--scene", default="valley")
    parser.add_argument("--budgets", type=int, nargs="+", default=[256])
    parser.add_argument("--max-wait", type=int, default=60, help="the staleness bound, frames")
    parser.add_argument("--res", type=int, default=16)
    parser.add_argument("--width", type=int, default=640)
    parser.add_argument("--height", type=int, default=360)
    parser.add_argument("--step", type=float, default=30.0, help="seconds the sun's clock jumps")
    parser.add_argument("--bin", type=Path, default=REPO_ROOT / "build" / "bin" / "nusselt")
    parser.add_argument("--game-option", action="append", default=[],
                        help="passed on to `nusselt game` (repeatable), e.g. --game-option=--budget-ms=300")
    bench_report.run(parser, measure, report, argv)


if __name__ == "__main__":
    main()
