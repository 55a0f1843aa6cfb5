"""Time and peak memory of `nusselt import` on a generated mesh of about a million triangles
(a closed torus, so the OpenVDB path runs; an open terrain grid with --open for the
simplification path), as a BENCHMARKS.md row.

    .venv/bin/python -m nusselt_harness.bench_import [--triangles 1000000] [--open]

The mesh is written as binary PLY into a temporary folder; the child's peak resident memory
comes from getrusage(RUSAGE_CHILDREN).
"""
from __future__ import annotations

import argparse
import resource
import subprocess
import tempfile
import time
from pathlib import Path

import numpy as np

from . import bench_report
from .paths import REPO_ROOT


def torus(n_triangles: int, major=1.0, minor=0.35):
    nv = int(np.sqrt(n_triangles / 4))
    nu = n_triangles // (2 * nv)
    u, v = np.meshgrid(np.linspace(0, 2 * np.pi, nu, endpoint=False), np.linspace(0, 2 * np.pi, nv, endpoint=False),
                       indexing="ij")
    p = np.stack([(major + minor * np.cos(v)) * np.cos(u), minor * np.sin(v), (major + minor * np.cos(v)) * np.sin(u)],
                 axis=-1).reshape(-1, 3)
    i, j = np.meshgrid(np.arange(nu), np.arange(nv), indexing="ij")
    a, b = i * nv + j, ((i + 1) % nu) * nv + j
    c, d = ((i + 1) % nu) * nv + (j + 1) % nv, i * nv + (j + 1) % nv
    t = np.concatenate([np.stack([a, d, c], -1).reshape(-1, 3), np.stack([a, c, b], -1).reshape(-1, 3)])
    return p, t


def grid(n_triangles: int, size=100.0):
    n = int(np.sqrt(n_triangles / 2))
    s = np.linspace(-size / 2, size / 2, n + 1)
    x, z = np.meshgrid(s, s, indexing="ij")
    p = np.stack([x, 3 * np.sin(x / 7) * np.cos(z / 5), z], axis=-1).reshape(-1, 3)
    i, j = np.meshgrid(np.arange(n), np.arange(n), indexing="ij")
    a, b, c, d = i * (n + 1) + j, i * (n + 1) + j + 1, (i + 1) * (n + 1) + j + 1, (i + 1) * (n + 1) + j
    t = np.concatenate([np.stack([a, b, c], -1).reshape(-1, 3), np.stack([a, c, d], -1).reshape(-1, 3)])
    return p, t


def write_binary_ply(path: Path, p: np.ndarray, t: np.ndarray):
    head = (f"ply\nformat binary_little_endian 1.0\nelement vertex {len(p)}\nproperty float x\nproperty float y\n"
            f"property float z\nelement face {len(t)}\nproperty list uchar int vertex_indices\nend_header\n").encode()
    faces = np.zeros(len(t), dtype=[("n", "u1"), ("v", "<i4", 3)])
    faces["n"], faces["v"] = 3, t
    path.write_bytes(head + p.astype("<f4").tobytes() + faces.tobytes())


def measure(args) -> dict:
    p, t = (grid if args.open else torus)(args.triangles)
    with tempfile.TemporaryDirectory() as tmp:
        source = Path(tmp) / "big.ply"
        write_binary_ply(source, p, t)
        start = time.perf_counter()
        done = subprocess.run([str(args.bin), "import", str(source), "-o", str(Path(tmp) / "big.numeta")],
                              capture_output=True, text=True)
        seconds = time.perf_counter() - start
        if done.returncode != 0:
            raise SystemExit(done.stdout + done.stderr)
        peak_mib = resource.getrusage(resource.RUSAGE_CHILDREN).ru_maxrss / 1024
        summary = done.stdout.splitlines()[0].split(": ", 1)[1]
    return {"mesh": "open grid" if args.open else "closed torus", "triangles": len(t), "vertices": len(p),
            "seconds": seconds, "peak_mib": peak_mib, "summary": summary, "machine": bench_report.machine()}


def report(m: dict) -> str:
    return (f"| {m['mesh']} | {m['triangles']:,} | {m['vertices']:,} | {m['seconds']:.1f} | {m['peak_mib']:,.0f} | "
            f"{m['machine']['cores']} | {m['summary']} |")


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--triangles", type=int, default=1_000_000)
    parser.add_argument("--open", action="store_true", help="an open terrain grid instead of a closed torus")
    parser.add_argument("--bin", type=Path, default=REPO_ROOT / "build" / "bin" / "nusselt")
    bench_report.run(parser, measure, report, argv)


if __name__ == "__main__":
    main()
