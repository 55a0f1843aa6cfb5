"""The engine's flattened scenes in numpy: what `nusselt scene flatten SCENE FOLDER` writes
(engine/scene/flat_scene_files.h), so that the harness runs its kernels and baselines on the
engine's own built-in scenes (cornell, valley, ...) exactly as the engine flattened them."""
from __future__ import annotations

import json
import subprocess
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from .layout import GPU_CHILD_RANGE, GPU_CLUSTER_NODE, GPU_LOD_LEVEL, GPU_MATERIAL, GPU_POINT, GPU_SUN, GPU_TRIANGLE


@dataclass
class FlatScene:
    points: np.ndarray      # GPU_POINT
    triangles: np.ndarray   # GPU_TRIANGLE, every level of every instance
    children: np.ndarray    # GPU_CHILD_RANGE, parallel to triangles
    levels: np.ndarray      # GPU_LOD_LEVEL
    materials: np.ndarray   # GPU_MATERIAL
    nudges: np.ndarray      # (points, 3) float32, world space
    background: tuple
    instances: list         # dicts: name, first_point, point_count, first_level, level_count
    nodes: np.ndarray       # GPU_CLUSTER_NODE: the view hierarchy (engine/scene/cluster_tree.h), maybe empty
    tree_roots: np.ndarray  # (entries, 2) uint32: its root entries, the see-through group's first
    see_through_tree_roots: int
    walk_roots: dict        # "coarsest", "finest": (entries (n, 2) uint32, see-through entries first)
    shaded: np.ndarray           # SHADED_REFINEMENT: flat patches' coarse triangles (engine/scene/flatten.h)
    shading_samples: np.ndarray  # SHADING_SAMPLE: the finest points below them, with their weights
    radiance_tolerance: float    # scene::kRadianceTolerance
    # What the sun pass reads (engine/scene/sun_table.h): per triangle a sphere (x, y, z, radius)
    # around it and everything below it, and GPU_SUN per sun where the flattening's time placed it.
    triangle_bounds: np.ndarray
    suns: np.ndarray
    time: float

    def emission(self) -> np.ndarray:
        return self.materials["emission"][self.points["material"]].astype(np.float64)

    def lod_roots(self, lod: bool = True) -> tuple[np.ndarray, int]:
        """Where each view's walk starts (engine/scene/walk_roots.h): with LOD the view hierarchy's
        roots where the scene has one, else instance_roots; the see-through group first, and how
        many entries it holds."""
        if lod and len(self.nodes):
            return self.tree_roots, self.see_through_tree_roots
        return self.instance_roots(lod)

    def instance_roots(self, lod: bool) -> tuple[np.ndarray, int]:
        """Every instance's coarsest level with `lod`, else its finest, the view hierarchy aside: the
        entries `nusselt scene flatten` wrote, and how many of them are see-through."""
        return self.walk_roots["coarsest" if lod else "finest"]

    def finest_triangles(self) -> np.ndarray:
        parts = []
        for inst in self.instances:
            level = self.levels[inst["first_level"] + inst["level_count"] - 1]
            parts.append(self.triangles[level["first_triangle"]:level["first_triangle"] + level["triangle_count"]])
        return np.concatenate(parts) if parts else np.zeros(0, GPU_TRIANGLE)


# The tables of flat patches' refinement by radiance (engine/scene/flat_scene_files.cpp): host-side
# structs, not GPU ones, so not in gpu_layout.h.
SHADED_REFINEMENT = np.dtype([("triangle", "<u4"), ("first_sample", "<u4"), ("sample_count", "<u4"),
                              ("geometric_distance", "<f4"), ("shading_distance", "<f4")])
SHADING_SAMPLE = np.dtype([("point", "<u4"), ("weights", "<f4", (3,))])


def _load(path: Path, dtype: np.dtype) -> np.ndarray:
    array = np.load(path)
    if array.dtype != dtype:
        raise ValueError(f"{path}: dtype {array.dtype}, expected {dtype} (shaders/gpu_layout.h)")
    return array


def entries(ranges: list) -> np.ndarray:
    """Walk entries as flat.json lists them, [[first, count_level], ...], as (n, 2) uint32."""
    return np.array(ranges, dtype=np.uint32).reshape(-1, 2)


def load_flat_scene(folder: Path | str) -> FlatScene:
    folder = Path(folder)
    meta = json.loads((folder / "flat.json").read_text())
    # flat.json names its tables (NAME.CRC.npy, engine/scene/flat_scene_files.h); older writers
    # used NAME.npy.
    tables = {name: folder / meta.get("tables", {}).get(name, f"{name}.npy")
              for name in ("points", "triangles", "children", "levels", "materials", "nudges", "nodes", "shaded",
                           "shading_samples", "triangle_bounds", "suns")}
    nudges = np.load(tables["nudges"])["xyzw"][:, :3]
    tree = meta["cluster_tree"]
    return FlatScene(_load(tables["points"], GPU_POINT), _load(tables["triangles"], GPU_TRIANGLE),
                     _load(tables["children"], GPU_CHILD_RANGE), _load(tables["levels"], GPU_LOD_LEVEL),
                     _load(tables["materials"], GPU_MATERIAL), nudges, tuple(meta["background"]),
                     meta["instances"], _load(tables["nodes"], GPU_CLUSTER_NODE),
                     entries(tree["roots"]), int(tree["see_through_roots"]),
                     {level: (entries(r["ranges"]), int(r["see_through"]))
                      for level, r in meta["instance_roots"].items()},
                     _load(tables["shaded"], SHADED_REFINEMENT), _load(tables["shading_samples"], SHADING_SAMPLE),
                     float(meta["radiance_tolerance"]), np.load(tables["triangle_bounds"])["xyzw"],
                     _load(tables["suns"], GPU_SUN), float(meta["time"]))


def flatten_with_engine(nusselt: Path | str, scene: str, folder: Path | str, time: float = 0.0) -> FlatScene:
    """Runs `nusselt scene flatten` and loads the result."""
    subprocess.run([str(nusselt), "scene", "flatten", scene, str(folder), "--time", str(time)], check=True,
                   capture_output=True, timeout=600)
    return load_flat_scene(folder)
