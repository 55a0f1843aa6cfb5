"""A low sun behind a wall and the valley's probes at the game's start: the sun pass against the
suns drawn in the views' pixels (`--suns-in-views`, the way before it), with and without
`--sharp-emitters`.

    .venv/bin/python -m nusselt_harness.bench_sun   (run with harness/ on PYTHONPATH)

- The wall (tests/data/scenes/low_sun_wall.json): a grey ground, a vertex every 2 m, beside a
  black wall 10 m high, a 0.53 degree sun behind it at 22, 16, 10 and 6 degrees (`--time` 8, 14,
  20, 24). The exact E of every ground point is the unoccluded E times the share of the sun's disk
  above the plane through the point and the wall's top edge, cosine-weighted, parallax included
  (the disk taken flat: relative error about 1e-5). Errors in % of each point's unoccluded E;
  "shadowed": points below half of it, the kernel's against the exact count.
- The valley at time 0 (the sun 14 degrees up), every 500th point, R = 16, against
  `nusselt reference --mode consistent --bounces 0 --spp 4096`: relative error over the probes the
  reference sees lit, and the probes off by more than 5 % beyond 3 reference standard errors.
Every run is one `nusselt irradiance` command in this run, so its views/s compare.
"""
from __future__ import annotations

import argparse
import json
import re
import subprocess
import tempfile
from pathlib import Path

import numpy as np

from . import bench_report
from .bench_accuracy import run_reference
from .flat_scene import flatten_with_engine
from .paths import REPO_ROOT

WALL = REPO_ROOT / "tests" / "data" / "scenes" / "low_sun_wall.json"
WALL_TOP = 10.0
TIMES = (8, 14, 20, 24)  # 22, 16, 10, 6 degrees
RESOLUTIONS = (8, 16, 32, 64)
MODES = {"sun pass": [], "suns in views": ["--suns-in-views"],
         "suns in views, sharp emitters": ["--suns-in-views", "--sharp-emitters"]}


def irradiance(binary: Path, scene: str, out: Path, *options: str) -> tuple[np.ndarray, float]:
    """E per point (points x 3) and pass 0's views/s (sun pass included) of one run."""
    done = subprocess.run([str(binary), "irradiance", scene, "--out", str(out), *options], check=True,
                          capture_output=True, text=True, timeout=3600)
    rows = [line for line in done.stdout.splitlines() if re.match(r"\| 0 \|", line)]
    views_per_s = float(rows[0].split("|")[4])
    return np.load(out)[:, 6:9].astype(np.float64), views_per_s


def disk_above_edge(o, n, c, r, occluded):
    """What a sun of radiance 1 (centre c, radius r) gives view origins o (k x 3) with normals n:
    the cosine-weighted solid angle of its disk above the plane through o and the wall's top edge
    (tests/cpp/gi/sun_light_test.cpp, disk_above_edge, says how)."""
    to_sun = c - o
    dist = np.linalg.norm(to_sun, axis=1, keepdims=True)
    a = to_sun / dist
    b = np.arcsin(r / dist[:, 0])
    m = np.cross(np.array([1.0, 0, 0]), np.array([0, WALL_TOP, 0]) - o)
    m /= np.linalg.norm(m, axis=1, keepdims=True)
    m *= np.sign(m[:, 1:2])
    sin_delta = np.sum(m * a, axis=1)
    e = m - sin_delta[:, None] * a
    e /= np.linalg.norm(e, axis=1, keepdims=True)
    s0 = np.clip(-sin_delta / np.sqrt(1 - sin_delta**2), -b, b) if occluded else -b
    w0 = np.sqrt(np.maximum(0, b * b - s0 * s0))
    chords = b * b * np.pi / 2 - s0 * w0 - b * b * np.arcsin(s0 / b)
    moment = 2 / 3 * w0**3
    return np.sum(n * a, axis=1) * chords + np.sum(n * e, axis=1) * moment


def wall_measure(binary: Path, tmp: Path) -> list[dict]:
    sun = json.loads(WALL.read_text())["suns"][0]
    radius = sun["distance"] * np.tan(np.radians(sun["angular_diameter_deg"] / 2))
    flat = flatten_with_engine(binary, str(WALL), tmp / "wall_flat")
    ground = next(i for i in flat.instances if i["name"] == "ground")
    sun_instance = next(i for i in flat.instances if i["name"] == "sun")
    g = np.arange(ground["first_point"], ground["first_point"] + ground["point_count"])
    s = np.arange(sun_instance["first_point"], sun_instance["first_point"] + sun_instance["point_count"])
    rows = []
    for t in TIMES:
        table = None
        for res in RESOLUTIONS:
            for mode, flags in MODES.items():
                if "--sharp-emitters" in flags and res == 64:
                    continue  # the variant covers R <= 32
                e, views_per_s = irradiance(binary, str(WALL), tmp / "wall.npy", "--time", str(t), "--res", str(res),
                                            *flags)
                table = np.load(tmp / "wall.npy")
                centre = table[s, 0:3].astype(np.float64).mean(axis=0)  # the sun's sphere, placed at t
                n = table[g, 3:6].astype(np.float64)
                o = table[g, 0:3].astype(np.float64) + flat.nudges[g].astype(np.float64) + 1e-5 * n
                radiance = sun["radiance"][1]
                open_e = disk_above_edge(o, n, centre, radius, False) * radiance
                exact = disk_above_edge(o, n, centre, radius, True) * radiance
                err = np.abs(e[g, 1] - exact) / open_e
                rows.append({"time": t, "elevation": float(np.degrees(np.arcsin((centre[1]) / np.linalg.norm(centre - [0, 0, 30])))),
                             "res": res, "mode": mode, "mean": float(err.mean()), "max": float(err.max()),
                             "shadowed": int((e[g, 1] < 0.5 * open_e).sum()),
                             "shadowed_exact": int((exact < 0.5 * open_e).sum()), "views_per_s": views_per_s})
    return rows


def valley_measure(binary: Path, tmp: Path, stride: int, spp: int) -> dict:
    _, ref = run_reference(binary, "valley", "consistent", 0, spp, stride, tmp / "valley_ref.npy")
    probes = np.arange(0, len(ref), stride)
    e_ref, se = ref[probes, 6:9].astype(np.float64), ref[probes, 12:15].astype(np.float64)
    lit = e_ref[:, 1] > 1e-3 * e_ref[:, 1].max()
    out = {"probes": int(lit.sum()), "stride": stride, "spp": spp, "rows": []}
    for mode, flags in MODES.items():
        e, views_per_s = irradiance(binary, "valley", tmp / "valley.npy", "--res", "16", "--stride", str(stride), *flags)
        e = e[probes]
        rel = np.abs(e[lit, 1] - e_ref[lit, 1]) / e_ref[lit, 1]
        beyond = (np.abs(e[lit, 1] - e_ref[lit, 1]) - 3 * se[lit, 1]) / e_ref[lit, 1]
        worst = int(probes[lit][np.argmax(rel)])
        out["rows"].append({"mode": mode, "mean": float(rel.mean()), "median": float(np.median(rel)),
                            "over_5": int((beyond > 0.05).sum()), "over_20": int((rel > 0.2).sum()),
                            "worst_point": worst, "worst": float(rel.max()), "views_per_s": views_per_s})
    return out


def measure(args) -> dict:
    with tempfile.TemporaryDirectory() as tmp:
        tmp = Path(tmp)
        measured = {"machine": bench_report.machine(), "wall": wall_measure(args.bin, tmp)}
        if not args.no_valley:
            measured["valley"] = valley_measure(args.bin, tmp, args.valley_stride, args.valley_spp)
    return measured


def report(m: dict) -> str:
    lines = [bench_report.machine_line(m["machine"]), "",
             "A low sun behind a wall (error in % of each point's unoccluded E; shadowed points: kernel / exact):", ""]
    header = ["elevation", "R"] + [f"{mode}: mean / max %, shadowed" for mode in MODES]
    rows = []
    for t in TIMES:
        for res in RESOLUTIONS:
            cells = []
            got = {r["mode"]: r for r in m["wall"] if r["time"] == t and r["res"] == res}
            for mode in MODES:
                r = got.get(mode)
                cells.append("—" if r is None else
                             f"{100 * r['mean']:.2f} / {100 * r['max']:.1f}, {r['shadowed']} / {r['shadowed_exact']}")
            first = next(iter(got.values()))
            rows.append([f"{first['elevation']:.0f}°", res] + cells)
    lines.append(bench_report.table(header, rows))
    lines += ["", "Views per second (pass 0, the sun pass included), mean over the elevations:", ""]
    speed_rows = []
    for res in RESOLUTIONS:
        cells = []
        for mode in MODES:
            v = [r["views_per_s"] for r in m["wall"] if r["res"] == res and r["mode"] == mode]
            cells.append(f"{np.mean(v):.0f}" if v else "—")
        speed_rows.append([res] + cells)
    lines.append(bench_report.table(["R"] + list(MODES), speed_rows))
    if "valley" in m:
        v = m["valley"]
        lines += ["", f"The valley at time 0 (sun 14°), R = 16, every {v['stride']}th point, {v['probes']} lit probes, "
                  f"against `reference --mode consistent --bounces 0 --spp {v['spp']}`:", ""]
        # No views/s here: a few hundred views, whose pass 0 also holds the kernel's compilation
        # when the shader cache is cold.
        lines.append(bench_report.table(
            ["mode", "mean %", "median %", "> 5 % beyond 3 stderr", "> 20 %", "worst (point)"],
            [[r["mode"], f"{100 * r['mean']:.2f}", f"{100 * r['median']:.2f}", r["over_5"], r["over_20"],
              f"{100 * r['worst']:.1f} ({r['worst_point']})"] for r in v["rows"]]))
    return "\n".join(lines)


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--bin", type=Path, default=REPO_ROOT / "build" / "bin" / "nusselt")
    parser.add_argument("--no-valley", action="store_true", help="the wall only")
    parser.add_argument("--valley-stride", type=int, default=500)
    parser.add_argument("--valley-spp", type=int, default=4096)
    bench_report.run(parser, measure, report, argv)


if __name__ == "__main__":
    main()
