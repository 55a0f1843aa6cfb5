"""A projection variant for the benchmark: hemicube views (Cohen and Greenberg 1985) through the
ordinary GL pipeline (shaders/baseline/hemicube.vert with hemisphere_raster.frag). Each view is
five 90-degree perspective renders at the view origin: the top face (R x R) and the upper halves
of the four side faces. A pixel weighs the cosine-weighted solid angle its centre direction
covers, cos(theta) dA / |d|^3, normalized so that the weights sum to 1 (a uniform environment
stays exactly pi L); E = pi * sum(w L). Unlike the kernel it samples pixel centres, shades at
pixel resolution and resolves depth in a 24-bit buffer (near plane 1/1000 of the scene, with
depth clamping so nothing nearer is clipped). Its views start where the kernel's do (lifted
and nudged), so the comparison measures the projection alone.
"""
from __future__ import annotations

import moderngl
import numpy as np

from .hemisphere import DEFAULT_ORIGIN_OFFSET
from .paths import SHADER_ROOT
from .reference import view_basis
from .shader_source import ShaderError, expand_shader
from .view_atlas import ViewAtlas, opaque_finest_triangles, scene_diagonal

GL_DEPTH_CLAMP = 0x864F

# Face frames (rows right, up, forward) in view space: (right x up) = forward, up along +z for sides.
FACES = [np.array(f, dtype=np.float64) for f in (
    [[1, 0, 0], [0, 1, 0], [0, 0, 1]],     # top, along the normal
    [[0, 1, 0], [0, 0, 1], [1, 0, 0]],     # +x
    [[0, -1, 0], [0, 0, 1], [-1, 0, 0]],   # -x
    [[-1, 0, 0], [0, 0, 1], [0, 1, 0]],    # +y
    [[1, 0, 0], [0, 0, 1], [0, -1, 0]],    # -y
)]


def face_weights(res: int) -> np.ndarray:
    """(5, res, res) weights of the faces' pixels (rows bottom to top, as GL reads them back)."""
    c = (2 * np.arange(res) + 1 - res) / res  # pixel centres in [-1, 1]
    a, b = np.meshgrid(c, c, indexing="xy")  # a: right, b: up (row index = up)
    r2 = 1 + a * a + b * b
    weights = np.zeros((5, res, res))
    for k, face in enumerate(FACES):
        direction = a[..., None] * face[0] + b[..., None] * face[1] + face[2]  # view space
        cos_theta = np.maximum(direction[..., 2], 0.0) / np.sqrt(r2)
        weights[k] = cos_theta / r2 ** 1.5  # cos(theta) times the solid angle of a pixel (up to dA)
    return weights / weights.sum()


class Hemicube:
    def __init__(self, ctx: moderngl.Context, res: int = 32):
        self.ctx, self.res = ctx, res
        vert = expand_shader(SHADER_ROOT, "baseline/hemicube.vert")
        frag = expand_shader(SHADER_ROOT, "baseline/hemisphere_raster.frag")
        try:
            self.program = ctx.program(vertex_shader=vert.text, fragment_shader=frag.text)
        except moderngl.Error as error:
            raise ShaderError(f"hemicube shaders failed to compile: {error}") from None
        self.weights = face_weights(res)

    def release(self):
        self.program.release()

    def run_flat(self, flat, radiance: np.ndarray, views, origin_offset: float = DEFAULT_ORIGIN_OFFSET) -> np.ndarray:
        """Irradiance (len(views), 3) at the given points of an engine-flattened scene (finest
        levels, opaque triangles: as the other GL-pipeline baseline)."""
        positions = flat.points["position"].astype(np.float64)
        normals = flat.points["normal"].astype(np.float64)
        far = scene_diagonal(positions)
        # With depth clamping, geometry nearer than `near` is drawn (at depth 0) instead of
        # clipped away, so a crease point still sees the wall beside it; `near` can then be far
        # enough for the 24-bit depth buffer to separate the Cornell light from the ceiling
        # 0.5 mm above it (resolution d^2 / (near 2^24): 7 um at 0.4 m).
        near = far * 1e-3
        views = np.asarray(views)
        res = self.res
        out = np.zeros((len(views), 3))
        with ViewAtlas(self.ctx, self.program, positions, radiance, opaque_finest_triangles(flat), len(views),
                       5 * res, res) as atlas:
            self.ctx.enable_direct(GL_DEPTH_CLAMP)
            self.program["u_near"], self.program["u_far"] = near, far
            for n, point in enumerate(views):
                basis = view_basis(normals[point] / np.linalg.norm(normals[point]))
                self.program["u_view_rotation"].write(basis.T.astype("f4").tobytes())
                self.program["u_view_point"] = tuple(positions[point])
                # The kernel's view origin: lifted along the normal and nudged into the point's triangles.
                offset = basis @ np.asarray(flat.nudges[point], dtype=np.float64) + (0.0, 0.0, origin_offset)
                self.program["u_view_offset"] = tuple(offset)
                for k, face in enumerate(FACES):
                    self.program["u_face"].write(face.T.astype("f4").tobytes())
                    atlas.draw(n, k * res, res)
            pixels = atlas.read()
            for n in range(len(views)):
                tiles = atlas.tile(pixels, n).reshape(res, 5, res, 3).transpose(1, 0, 2, 3)
                out[n] = np.pi * (tiles * self.weights[..., None]).sum(axis=(0, 1, 2))
            self.ctx.disable_direct(GL_DEPTH_CLAMP)
        return out
