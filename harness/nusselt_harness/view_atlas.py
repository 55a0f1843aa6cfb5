"""What the benchmark's GL-pipeline variants (raster_baseline.py, hemicube.py) share: the finest
opaque triangles of a flattened scene as one vertex buffer (position, radiance), and an atlas
framebuffer with one tile per view that is drawn into tile by tile and read back once."""
from __future__ import annotations

import moderngl
import numpy as np

from .gl import park_framebuffer
from .layout import CONSTANTS


def opaque_finest_triangles(flat) -> np.ndarray:
    """(triangles, 3) point indices of the finest levels without the see-through materials, which
    the GL-pipeline versions do not blend (the write-up's first version had no LOD either)."""
    tris = flat.finest_triangles()
    tris = tris[flat.materials["kind"][tris["material"]] < CONSTANTS["NU_MATERIAL_TRANSPARENT"]]
    return np.stack([tris["a"], tris["b"], tris["c"]], axis=1).astype(np.int64)


def scene_diagonal(positions: np.ndarray) -> float:
    """A far plane that follows the scene's extent (a 24-bit depth buffer then resolves it)."""
    return 1.01 * float(np.linalg.norm(positions.max(axis=0) - positions.min(axis=0))) + 1e-6


class ViewAtlas:
    """Tiles of tile_w x tile_h pixels, one per view, about square overall; depth test on, no
    culling. Use as a context manager: leaving it parks the framebuffer and releases everything."""

    def __init__(self, ctx: moderngl.Context, program: moderngl.Program, positions, radiance, triangles,
                 views: int, tile_w: int, tile_h: int):
        self.ctx, self.tile_w, self.tile_h = ctx, tile_w, tile_h
        vertices = np.concatenate([positions[triangles].reshape(-1, 3), np.asarray(radiance)[triangles].reshape(-1, 3)],
                                  axis=1).astype("f4")
        self.vbo = ctx.buffer(vertices.tobytes())
        self.vao = ctx.vertex_array(program, [(self.vbo, "3f 3f", "a_position", "a_radiance")])
        self.per_row = int(np.ceil(np.sqrt(views)))
        self.size = (self.per_row * tile_w, int(np.ceil(views / self.per_row)) * tile_h)
        self.colour = ctx.texture(self.size, 4, dtype="f4")
        self.depth = ctx.depth_texture(self.size)
        self.fbo = ctx.framebuffer(color_attachments=[self.colour], depth_attachment=self.depth)
        self.fbo.use()
        self.fbo.clear(0.0, 0.0, 0.0, 0.0, depth=1.0)
        ctx.enable(moderngl.DEPTH_TEST)
        ctx.disable(moderngl.CULL_FACE)

    def origin(self, n: int) -> tuple[int, int]:
        """Lower-left pixel of view n's tile."""
        return (n % self.per_row) * self.tile_w, (n // self.per_row) * self.tile_h

    def draw(self, n: int, x: int = 0, width: int | None = None):
        """Draws the triangles into view n's tile, or into its columns [x, x + width)."""
        ox, oy = self.origin(n)
        self.fbo.viewport = (ox + x, oy, self.tile_w if width is None else width, self.tile_h)
        self.vao.render(moderngl.TRIANGLES)

    def read(self) -> np.ndarray:
        """The whole atlas, (height, width, 4) float32, bottom row first."""
        return np.frombuffer(self.fbo.read(viewport=(0, 0, *self.size), components=4, dtype="f4"),
                             dtype="f4").reshape(self.size[1], self.size[0], 4)

    def tile(self, pixels: np.ndarray, n: int) -> np.ndarray:
        x, y = self.origin(n)
        return pixels[y:y + self.tile_h, x:x + self.tile_w, :3]

    def __enter__(self):
        return self

    def __exit__(self, *exc):
        park_framebuffer(self.ctx)  # before releasing the bound one (gl.py)
        for obj in (self.fbo, self.colour, self.depth, self.vao, self.vbo):
            obj.release()
