"""Runs shaders/gi/sun_light.comp, the sun pass: every sun's direct irradiance at each point, from
rays over its disk against the finest triangles (gi::SunLightPass on the C++ side), for the
kernel to add to what its views see (its u_sun_count)."""
from __future__ import annotations

import moderngl
import numpy as np

from .buffers import read_array, storage_buffer
from .gl import compile_compute
from .layout import CONSTANTS, GPU_CLUSTER_NODE, GPU_SUN_STATS

# Points per dispatch, one workgroup each (gi::kSunPassChunk).
CHUNK = 4096


class SunLightPass:
    def __init__(self, ctx: moderngl.Context):
        self.ctx = ctx
        self.shader = compile_compute(ctx, "gi/sun_light.comp")

    def release(self):
        self.shader.release()

    def run(self, flat, views: np.ndarray, origin_offset: float) -> np.ndarray:
        """The suns' E at `views` of an engine-flattened scene (flat_scene.FlatScene, with its
        suns and triangle bounds) as (points, 4) float32, w = 0, zero elsewhere. The walk starts
        from the scene's hierarchy whatever the views draw (flat.lod_roots(True), as
        gi::SunLightPass does): it ends on the finest triangles either way. Raises RuntimeError where the walk overflowed or the driver cut
        its loops short (gi::SunLightPass::run refuses the same)."""
        count = len(flat.points)
        views = np.asarray(views, dtype=np.uint32)
        roots, _ = flat.lod_roots(True)

        def table(a):  # a zero-sized SSBO cannot be bound
            return a if len(a) else np.zeros(1, a.dtype)

        bind = {name[len("NU_BIND_"):]: value for name, value in CONSTANTS.items() if name.startswith("NU_BIND_")}
        nudge4 = np.zeros((count, 4), dtype=np.float32)
        nudge4[:, :3] = flat.nudges
        tables = {"POINTS": flat.points, "TRIANGLES": table(flat.triangles), "MATERIALS": table(flat.materials),
                  "VIEWS": table(views), "NUDGES": nudge4, "CHILDREN": table(flat.children),
                  "ROOTS": table(np.ascontiguousarray(roots, dtype=np.uint32)),
                  "NODES": table(flat.nodes if len(flat.nodes) else np.zeros(0, GPU_CLUSTER_NODE)),
                  "SUNS": table(flat.suns), "TRIANGLE_BOUNDS": table(np.ascontiguousarray(flat.triangle_bounds))}
        buffers = {name: storage_buffer(self.ctx, a, binding=bind[name]) for name, a in tables.items()}
        buffers["SUN_LIGHT_OUT"] = storage_buffer(self.ctx, nbytes=16 * max(1, count), binding=bind["SUN_LIGHT_OUT"])
        stats = storage_buffer(self.ctx, np.full(2 * CHUNK, CONSTANTS["NU_VIEW_UNRENDERED"], dtype=np.uint32))
        shader = self.shader
        shader["u_root_count"] = len(roots)
        shader["u_sun_count"] = len(flat.suns)
        shader["u_origin_offset"] = origin_offset
        flags, tested = [], []
        for base in range(0, len(views), CHUNK):
            n = min(CHUNK, len(views) - base)
            stats.write(np.full(2 * CHUNK, CONSTANTS["NU_VIEW_UNRENDERED"], dtype=np.uint32).tobytes())
            stats.bind_to_storage_buffer(bind["SUN_STATS"])
            shader["u_view_base"] = base
            shader["u_view_count"] = n
            shader.run(n)
            self.ctx.memory_barrier()
            rows = read_array(stats, GPU_SUN_STATS)[:n]
            flags.append(rows["flags"])
            tested.append(rows["triangles_tested"])
        light = read_array(buffers["SUN_LIGHT_OUT"], np.float32, (max(1, count), 4))[:count]
        for b in [*buffers.values(), stats]:
            b.release()
        flags = np.concatenate(flags) if flags else np.zeros(0, np.uint32)
        bad = np.flatnonzero(flags)
        if len(bad):
            raise RuntimeError(f"the sun pass at point {views[bad[0]]} failed (flags {flags[bad[0]]:#x}): "
                               "its walk overflowed or the driver cut its loops short")
        self.triangles_tested = np.concatenate(tested) if tested else np.zeros(0, np.uint32)
        return light
