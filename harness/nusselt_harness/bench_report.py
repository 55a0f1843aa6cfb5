"""Report writing for the benchmarks (bench_*.py), apart from their measurement.

A benchmark is two functions that meet only in plain data: `measure(args)` runs it and returns
what it measured (numbers, strings, lists, dicts: what JSON holds), `report(measured)` writes that
as the Markdown that BENCHMARKS.md quotes. `run` wires them to the command line with two options
of its own: `--save FILE` keeps the measurement as JSON beside the report, `--report FILE` reports
a saved one again without measuring. So a table's layout can change without rerunning an hour of
views, and a run on another machine (scripts/gpu-bench) comes back as numbers, not as text.
"""
from __future__ import annotations

import argparse
import json
import os
import platform
import tempfile
from pathlib import Path
from typing import Callable

import numpy as np


def table(header: list[str], rows: list[list]) -> str:
    """A Markdown table: the header, the rule, one line per row (cells as given, str() of each)."""
    lines = ["| " + " | ".join(header) + " |", "|" + "---|" * len(header)]
    lines += ["| " + " | ".join(str(cell) for cell in row) + " |" for row in rows]
    return "\n".join(lines)


def machine(ctx=None) -> dict:
    """Where a measurement ran: the CPU architecture and core count, and the GL renderer when a
    context is given."""
    m = {"machine": platform.machine(), "cores": os.cpu_count()}
    if ctx is not None:
        m |= {"renderer": ctx.info["GL_RENDERER"], "gl": ctx.info["GL_VERSION"]}
    return m


def machine_line(m: dict) -> str:
    gl = f", {m['renderer']}, {m['gl']}" if "renderer" in m else ""
    return f"Machine: {m['machine']}, {m['cores']} cores{gl}."


def _plain(value):
    """json.dump's fallback: numpy scalars and arrays as Python numbers and lists."""
    if isinstance(value, np.generic):
        return value.item()
    if isinstance(value, np.ndarray):
        return value.tolist()
    raise TypeError(f"a measurement holds {type(value).__name__}, which JSON cannot: {value!r}")


def save(measured: dict, path: Path):
    """Write the measurement as JSON, atomically: a failed write leaves no partial file."""
    path = Path(path)
    with tempfile.NamedTemporaryFile("w", dir=path.parent or ".", prefix=path.name, suffix=".tmp",
                                     delete=False) as f:
        try:
            json.dump(measured, f, indent=1, default=_plain)
            f.write("\n")
        except BaseException:
            f.close()
            os.unlink(f.name)
            raise
    os.replace(f.name, path)


def load(path: Path) -> dict:
    try:
        return json.loads(Path(path).read_text())
    except (OSError, json.JSONDecodeError) as e:
        raise SystemExit(f"--report {path}: not a saved measurement ({e})") from None


def add_options(parser: argparse.ArgumentParser):
    parser.add_argument("--save", type=Path, metavar="FILE", help="also write the measurement to FILE (JSON)")
    parser.add_argument("--report", type=Path, metavar="FILE",
                        help="report a measurement --save wrote, without measuring (the other options are ignored)")


def measurement(args: argparse.Namespace, measure: Callable[[argparse.Namespace], dict]) -> dict:
    """The saved measurement --report names, or a new one (kept where --save says, before any
    report is written: a report that fails loses no measurement)."""
    measured = load(args.report) if args.report else measure(args)
    if args.save:
        save(measured, args.save)
    return measured


def run(parser: argparse.ArgumentParser, measure: Callable[[argparse.Namespace], dict],
        report: Callable[[dict], str], argv=None) -> tuple[argparse.Namespace, dict, str]:
    """Parse the command line, measure (or load a saved measurement), print the report; returns
    the options, the measurement and the report."""
    add_options(parser)
    args = parser.parse_args(argv)
    measured = measurement(args, measure)
    text = report(measured)
    print(text)
    return args, measured, text
