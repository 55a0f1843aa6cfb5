"""The report of bench_accuracy: BENCHMARKS.md's section between its markers (or report.md in a
folder of its own), and the plots, from a measurement `bench_accuracy.measure` made or
`--save` kept (bench_report.py)."""
from __future__ import annotations

from pathlib import Path
from types import SimpleNamespace

import numpy as np

from .paths import REPO_ROOT

BEGIN, END = "<!-- bench_accuracy:begin -->", "<!-- bench_accuracy:end -->"
COMMAND = "PYTHONPATH=harness .venv/bin/python -m nusselt_harness.bench_accuracy"


def pareto(rows):
    """Rows no other row beats in both time and mean error (consistent reference)."""
    return [r for r in rows if not any(o.seconds_per_view <= r.seconds_per_view
                                       and o.consistent["mean"] < r.consistent["mean"] and o is not r for o in rows)]


def percent(x, missing="–"):
    return missing if x is None else f"{100 * x:.2f} %"


def markdown(rows, extra, command, plots) -> str:
    """BENCHMARKS.md's section: the references, then per scene and bounce count every method's row."""
    lines = [BEGIN, "", f"Regenerate with `{command}` (one run, {extra['seconds']:.0f} s). Machine: "
             f"{extra['machine']}, {extra['cores']} cores, GL renderer {extra['renderer']} ({extra['gl']}); "
             "times are wall-clock seconds per view, upload and read-back included.", "",
             "References (`nusselt reference`, 16 stratified replicas per point; physical vs consistent is the "
             "vertex-lighting error of the model itself):", "",
             "| scene | B | rays per point | points | consistent s | physical s | median relative SE | "
             "physical vs consistent |",
             "|---|---|---|---|---|---|---|---|"]
    for scene, b, spp, n, tc, tp, se, pc in extra["references"]:
        lines.append(f"| {scene} | {b} | {spp} | {n} | {tc:.1f} | {tp:.1f} | {percent(se)} | {percent(pc)} |")
    for scene in dict.fromkeys(r.scene for r in rows):
        for b in sorted({r.bounces for r in rows if r.scene == scene}):
            subset = [r for r in rows if r.scene == scene and r.bounces == b]
            front = pareto(subset)
            lit = subset[0].consistent["points"]
            lines += ["", f"`{scene}`, B = {b} ({lit} lit points; **bold**: the Pareto front "
                          "against the consistent reference):", "",
                      "| method | setting | ms per view | triangles per view | mean rel. error | RMSE | p95 | max | "
                      "vs physical: mean | MC error at equal time | MC time at equal error |",
                      "|---|---|---|---|---|---|---|---|---|---|---|"]
            for r in subset:
                bold = "**" if r in front else ""
                tris = "–"
                if r.triangles_per_view is not None:
                    drawn, overflows = r.triangles_per_view
                    tris = f"{drawn:,.0f}" + (f" ({overflows:,.1f} overflows)" if overflows > 0 else "")
                outside = "–" if r.method.startswith("Monte Carlo") else "outside MC's range"
                equal_error = outside if r.mc_equal_error is None else f"{1000 * r.mc_equal_error:.3g} ms"
                c = r.consistent
                lines.append(f"| {bold}{r.method}{bold} | {r.setting} | {1000 * r.seconds_per_view:.3g} | {tris} | "
                             f"{percent(c['mean'])} | {percent(c['rmse'])} | {percent(c['p95'])} | "
                             f"{percent(c['max'])} | "
                             f"{percent(r.physical['mean'])} | {percent(r.mc_equal_time, outside)} | {equal_error} |")
    lines += ["", "Plots: " + ", ".join(f"`{p}`" for p in plots) + ".", "", END]
    return "\n".join(lines)


def plot(rows, extra, out: Path) -> list[str]:
    """Error against time per scene (B = 0), and the Cornell box's per-point error; the files' names."""
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    out.mkdir(parents=True, exist_ok=True)
    names = []
    for scene in dict.fromkeys(r.scene for r in rows):
        subset = [r for r in rows if r.scene == scene and r.bounces == 0]
        fig, ax = plt.subplots(figsize=(7, 4.5))
        for method in dict.fromkeys(r.method for r in subset):
            pts = [r for r in subset if r.method == method]
            ax.plot([1000 * r.seconds_per_view for r in pts], [100 * r.consistent["mean"] for r in pts], "o-",
                    label=method)
        front = sorted(pareto(subset), key=lambda r: r.seconds_per_view)
        ax.plot([1000 * r.seconds_per_view for r in front], [100 * r.consistent["mean"] for r in front], "k--", lw=1,
                label="Pareto front")
        ax.set_xscale("log")
        ax.set_yscale("log")
        ax.set_xlabel("milliseconds per view (this machine)")
        ax.set_ylabel("mean relative error vs consistent reference, %")
        ax.set_title(f"{scene}: error against time (B = 0)")
        ax.grid(True, which="both", alpha=0.3)
        ax.legend(fontsize=7)
        fig.tight_layout()
        name = f"error_vs_time_{scene}.png"
        fig.savefig(out / name, dpi=110)
        plt.close(fig)
        names.append(name)
    if "cornell_error" in extra:
        c = extra["cornell_error"]
        positions, error, lit = (np.asarray(c[key]) for key in ("positions", "error", "lit"))
        mean = c["mean"]
        # The box seen from its camera (at z = -0.8 m looking +z): x to the left on screen is -x.
        fig, ax = plt.subplots(figsize=(5.5, 5))
        order = np.argsort(-positions[:, 2])
        from matplotlib.colors import LogNorm
        shown = np.clip(100 * np.where(lit, error, np.nan), 0.01, 100)
        sc = ax.scatter(-positions[order, 0], positions[order, 1], c=shown[order], s=14, cmap="magma",
                        norm=LogNorm(vmin=0.01, vmax=100))
        fig.colorbar(sc, ax=ax, label="relative error of E, % (log scale; unlit points blank)")
        ax.set_aspect("equal")
        ax.set_title(f"cornell: kernel R = 32 area-weighted vs reference\nper point (mean {100 * mean:.2f} %)")
        ax.set_xticks([])
        ax.set_yticks([])
        fig.tight_layout()
        fig.savefig(out / "cornell_point_error.png", dpi=110)
        plt.close(fig)
        names.append("cornell_point_error.png")
    return names


def write(measured: dict, out: Path | None) -> str:
    """Write the report where the run asked (see bench_accuracy's --out); says what it wrote."""
    rows = [SimpleNamespace(**r) for r in measured["rows"]]
    quick = measured["quick"]
    command = COMMAND + (" --quick" if quick else "")
    if out is None and not quick:
        names = plot(rows, measured, REPO_ROOT / "docs" / "bench")
        text = markdown(rows, measured, command, [f"docs/bench/{n}" for n in names])
        bench = REPO_ROOT / "BENCHMARKS.md"
        current = bench.read_text()
        if BEGIN in current and END in current:
            current = current[:current.index(BEGIN)] + text + current[current.index(END) + len(END):]
        else:
            current = current.rstrip() + "\n\n## Run time against error (`bench_accuracy`)\n\n" + text + "\n"
        bench.write_text(current)
        return f"wrote BENCHMARKS.md and docs/bench/ ({measured['seconds']:.0f} s)"
    out = out or REPO_ROOT / "build" / "bench-quick"
    names = plot(rows, measured, out)
    (out / "report.md").write_text(markdown(rows, measured, command, names) + "\n")
    return f"wrote {out / 'report.md'} and {len(names)} plots ({measured['seconds']:.0f} s)"
