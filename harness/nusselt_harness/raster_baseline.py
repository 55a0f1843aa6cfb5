"""The benchmark's baseline: hemisphere views rendered one at a time through the ordinary GL
pipeline (shaders/baseline/hemisphere_raster.*), the source write-up's first version. Each view
is one draw call into its own R x R tile of an atlas; E = pi * mean over the tile's disk pixels.
"""
from __future__ import annotations

from types import SimpleNamespace

import moderngl
import numpy as np

from .paths import SHADER_ROOT
from .shader_source import ShaderError, expand_shader
from .hemisphere import DEFAULT_ORIGIN_OFFSET
from .layout import disk_pixel_count
from .reference import view_basis
from .scene import Scene
from .view_atlas import ViewAtlas, opaque_finest_triangles, scene_diagonal


def _program(ctx: moderngl.Context) -> moderngl.Program:
    vert = expand_shader(SHADER_ROOT, "baseline/hemisphere_raster.vert")
    frag = expand_shader(SHADER_ROOT, "baseline/hemisphere_raster.frag")
    try:
        return ctx.program(vertex_shader=vert.text, fragment_shader=frag.text)
    except moderngl.Error as error:
        raise ShaderError(f"baseline shaders failed to compile: {error}") from None


class RasterBaseline:
    def __init__(self, ctx: moderngl.Context, res: int = 32):
        self.ctx, self.res = ctx, res
        self.program = _program(ctx)
        k = (2 * np.arange(res) + 1 - res)
        self.disk = (k[None, :] ** 2 + k[:, None] ** 2) < res * res
        assert self.disk.sum() == disk_pixel_count(res)

    def release(self):
        self.program.release()

    def run(self, scene: Scene, radiance: np.ndarray, views, far: float | None = None,
            origin_offset: float = DEFAULT_ORIGIN_OFFSET) -> np.ndarray:
        """Irradiance (len(views), 3) of the given points of a harness scene."""
        return self.run_arrays(scene.point_positions, scene.point_normals, scene.triangle_indices, radiance, views,
                               far, origin_offset)

    def run_flat(self, flat, radiance: np.ndarray, views, far: float | None = None,
                 origin_offset: float = DEFAULT_ORIGIN_OFFSET) -> np.ndarray:
        """The same for an engine-flattened scene (flat_scene.FlatScene): its finest levels, as
        the write-up's version had no LOD, without the transparent, cloud and atmosphere
        triangles, which it does not blend (view_atlas.opaque_finest_triangles)."""
        return self.run_arrays(flat.points["position"].astype(np.float64), flat.points["normal"].astype(np.float64),
                               opaque_finest_triangles(flat), radiance, views, far, origin_offset)

    def run_arrays(self, positions, normals, tris, radiance, views, far, origin_offset) -> np.ndarray:
        """`far` defaults to the scene's bounding-box diagonal: the 24-bit depth buffer then
        resolves the scene's own scale (a far plane 1000x too far would merge the Cornell box's
        light with the ceiling 0.5 mm behind it)."""
        views = np.asarray(views)
        out = np.zeros((len(views), 3))
        with ViewAtlas(self.ctx, self.program, positions, radiance, tris, len(views), self.res, self.res) as atlas:
            self.program["u_far"] = scene_diagonal(positions) if far is None else far
            for n, point in enumerate(views):
                basis = view_basis(normals[point] / np.linalg.norm(normals[point]))
                # GLSL mat3 is column-major: write the transpose so that the shader multiplies by basis.
                self.program["u_view_rotation"].write(basis.T.astype("f4").tobytes())
                self.program["u_view_point"] = tuple(positions[point])
                self.program["u_view_offset"] = (0.0, 0.0, origin_offset)
                atlas.draw(n)
            pixels = atlas.read()
            for n in range(len(views)):
                out[n] = np.pi * atlas.tile(pixels, n)[self.disk].mean(axis=0)
        return out


class BaselineAsKernel:
    """RasterBaseline behind HemisphereKernel's interface (run(...).irradiance per point), so
    that the benchmarks run it through the same code."""

    def __init__(self, ctx: moderngl.Context, res: int):
        self.baseline = RasterBaseline(ctx, res)

    def run(self, scene: Scene, radiance: np.ndarray, views=None, **_):
        views = np.arange(len(scene.point_positions)) if views is None else np.asarray(views)
        irradiance = np.zeros((len(scene.point_positions), 3))
        irradiance[views] = self.baseline.run(scene, radiance, views)
        return SimpleNamespace(irradiance=irradiance)

    def release(self):
        self.baseline.release()
