"""Flat patches refined by the radiance they show: gi::refine_by_radiance
(gi/radiance_refinement.h), in numpy with the same float32 arithmetic in the same order, so that
the harness's views of a scene with patch levels are the engine's bit for bit
(tests/python/test_irradiance_command.py)."""
from __future__ import annotations

import numpy as np


def refine_by_radiance(flat, radiance: np.ndarray) -> np.ndarray:
    """The scene's children table with its shaded triangles' refinement distances for `radiance`
    (points x 3, as the kernel reads it: float32): the larger of the geometric distance and the
    shading distance times min(1, departure / (tolerance x brightest))."""
    children = flat.children.copy()
    shaded, samples = flat.shaded, flat.shading_samples
    if not len(shaded):
        return children
    light = np.asarray(radiance, dtype=np.float32)[:, :3]
    brightest = light[samples["point"]].max() if len(samples) else np.float32(0)
    corners = flat.triangles[shaded["triangle"]]
    owner = np.repeat(np.arange(len(shaded)), shaded["sample_count"])
    w = samples["weights"]
    shown = (w[:, 0:1] * light[corners["a"][owner]] + w[:, 1:2] * light[corners["b"][owner]]) + \
        w[:, 2:3] * light[corners["c"][owner]]
    off = np.abs(light[samples["point"]] - shown).max(axis=1)
    departure = np.maximum.reduceat(off, shaded["first_sample"].astype(np.intp))
    if brightest > 0:
        share = np.minimum(np.float32(1), departure / (np.float32(flat.radiance_tolerance) * brightest))
    else:
        share = np.zeros(len(shaded), np.float32)
    children["distance_threshold"][shaded["triangle"]] = np.maximum(shaded["geometric_distance"],
                                                                    share * shaded["shading_distance"])
    return children
