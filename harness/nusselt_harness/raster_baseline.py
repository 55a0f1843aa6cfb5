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
from .gl import park_framebuffer
from .hemisphere import DEFAULT_ORIGIN_OFFSET
from .layout import CONSTANTS, disk_pixel_count
from .reference import view_basis
from .scene import Scene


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
        triangles that the kernel does not draw yet either."""
        tris = flat.finest_triangles()
        tris = tris[flat.materials["kind"][tris["material"]] < CONSTANTS["NU_MATERIAL_TRANSPARENT"]]
        indices = np.stack([tris["a"], tris["b"], tris["c"]], axis=1).astype(np.int64)
        return self.run_arrays(flat.points["position"].astype(np.float64), flat.points["normal"].astype(np.float64),
                               indices, radiance, views, far, origin_offset)

    def run_arrays(self, positions, normals, tris, radiance, views, far, origin_offset) -> np.ndarray:
        """`far` defaults to the scene's bounding-box diagonal: the 24-bit depth buffer then
        resolves the scene's own scale (a far plane 1000x too far would merge the Cornell box's
        light with the ceiling 0.5 mm behind it)."""
        if far is None:
            far = 1.01 * float(np.linalg.norm(positions.max(axis=0) - positions.min(axis=0))) + 1e-6
        vertices = np.concatenate([positions[tris].reshape(-1, 3),
                                   np.asarray(radiance)[tris].reshape(-1, 3)], axis=1).astype("f4")
        vbo = self.ctx.buffer(vertices.tobytes())
        vao = self.ctx.vertex_array(self.program, [(vbo, "3f 3f", "a_position", "a_radiance")])
        views = np.asarray(views)
        per_row = int(np.ceil(np.sqrt(len(views))))
        size = (per_row * self.res, int(np.ceil(len(views) / per_row)) * self.res)
        colour = self.ctx.texture(size, 4, dtype="f4")
        depth = self.ctx.depth_texture(size)
        fbo = self.ctx.framebuffer(color_attachments=[colour], depth_attachment=depth)
        fbo.use()
        fbo.clear(0.0, 0.0, 0.0, 0.0, depth=1.0)
        self.ctx.enable(moderngl.DEPTH_TEST)
        self.ctx.disable(moderngl.CULL_FACE)
        self.program["u_far"] = far
        for n, point in enumerate(views):
            normal = normals[point] / np.linalg.norm(normals[point])
            basis = view_basis(normal)
            fbo.viewport = ((n % per_row) * self.res, (n // per_row) * self.res, self.res, self.res)
            # GLSL mat3 is column-major: write the transpose so that the shader multiplies by basis.
            self.program["u_view_rotation"].write(basis.T.astype("f4").tobytes())
            self.program["u_view_point"] = tuple(positions[point])
            self.program["u_view_offset"] = (0.0, 0.0, origin_offset)
            vao.render(moderngl.TRIANGLES)
        pixels = np.frombuffer(fbo.read(viewport=(0, 0, *size), components=4, dtype="f4"),
                               dtype="f4").reshape(size[1], size[0], 4)
        out = np.zeros((len(views), 3))
        for n in range(len(views)):
            x, y = (n % per_row) * self.res, (n // per_row) * self.res
            tile = pixels[y:y + self.res, x:x + self.res, :3]
            out[n] = np.pi * tile[self.disk].mean(axis=0)
        park_framebuffer(self.ctx)  # before releasing the bound one (gl.py)
        for obj in (fbo, colour, depth, vao, vbo):
            obj.release()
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
