"""Runs shaders/gi/hemisphere_view.comp: per-point irradiance from hemisphere views, and the
Jacobi bounce iteration on top of it."""
from __future__ import annotations

from dataclasses import dataclass

import moderngl
import numpy as np

from . import buffer_texture as bt
from .buffers import read_array, storage_buffer
from .gl import compile_compute
from .layout import (CONSTANTS, GPU_CHILD_RANGE, GPU_CLUSTER_NODE, GPU_CUT_ENTRY, GPU_LOD_LEVEL, GPU_VIEW_STATS,
                     VIEW_RESOLUTIONS, walk_ranges)
from .radiance_refinement import refine_by_radiance
from .scene import Scene
from .sun_light import SunLightPass

# Metres between a point and its view origin along the normal (shaders/gi/view_frame.glsl).
DEFAULT_ORIGIN_OFFSET = CONSTANTS["NU_VIEW_ORIGIN_OFFSET"]
# Refinement tolerance in pixels of the view's resolution (gi::kDefaultLodPixels).
DEFAULT_LOD_PIXELS = 1.0
# The resolutions at which `sharp_emitters` shades emitters below the pixel lattice (NU_SHARP_ON in
# shaders/gi/hemisphere_view.comp: at R = 64 the pixels leave no shared memory for it).
SHARP_EMITTER_RESOLUTIONS = tuple(r for r in VIEW_RESOLUTIONS if r <= 32)


@dataclass
class ViewResult:
    irradiance: np.ndarray  # (points, 3) E, for the rendered points (others zero)
    radiance: np.ndarray    # (points, 3) L = Le + albedo E / pi
    stats: np.ndarray       # GPU_VIEW_STATS per view


# Kernel coverage modes (NU_COVERAGE in shaders/gpu_layout.h).
COVERAGE_MODES = {"point": "NU_COVERAGE_POINT", "area": "NU_COVERAGE_AREA"}


def _grown(ctx: moderngl.Context, table: moderngl.Buffer | None, size: int) -> moderngl.Buffer:
    """`table` if it holds `size` bytes, else a new buffer of that size (the old one released)."""
    if table is not None and table.size >= size:
        return table
    if table is not None:
        table.release()
    return ctx.buffer(reserve=size)


def with_other_sides(points: np.ndarray, views: np.ndarray) -> np.ndarray:
    """`views` and after them, in their order, the other side of each two-sided one not listed
    (scene/two_sided_points.h's with_other_sides)."""
    flags = points["flags"][views] if len(views) else np.zeros(0, np.uint32)
    other = np.where(flags & CONSTANTS["NU_SIDE_FRONT"], views + 1,
                     np.where(flags & CONSTANTS["NU_SIDE_BACK"], views - 1, views)).astype(np.uint32)
    listed = np.zeros(len(points), dtype=bool)
    listed[views] = True
    extra = []
    for o in other:
        if not listed[o]:
            extra.append(o)
            listed[o] = True
    return np.concatenate([views, np.array(extra, dtype=np.uint32)]) if extra else views


def uses_transmittance(materials: np.ndarray) -> bool:
    """Whether a material table has see-through kinds (the kernel's NU_TRANSMITTANCE variant)."""
    return bool(len(materials)) and bool((materials["kind"] >= CONSTANTS["NU_MATERIAL_TRANSPARENT"]).any())


# NU_TEXEL_TABLES: (texture unit, storage-buffer binding, texel format) of each table the kernel
# fetches as texels, as gi::HemisphereKernel::bind binds them: points (two texels each, the
# position first), triangles, radiance, materials (two texels), child ranges, nodes (three),
# roots and levels (five R32F each); and the unit of the winner table's view, which is image unit 0.
TEXEL_TABLES = tuple((CONSTANTS[f"NU_UNIT_{name}"], CONSTANTS[f"NU_BIND_{name}"], texel_format)
                     for name, texel_format in (("POINTS", bt.GL_RGBA32F), ("TRIANGLES", bt.GL_RGBA32UI),
                                                ("RADIANCE_IN", bt.GL_RGBA32F), ("MATERIALS", bt.GL_RGBA32F),
                                                ("CHILDREN", bt.GL_RGB32UI), ("NODES", bt.GL_RGBA32UI),
                                                ("ROOTS", bt.GL_RG32UI), ("LEVELS", bt.GL_R32F)))
WINNER_UNIT = CONSTANTS["NU_UNIT_WINNERS"]
# The kernel's storage-buffer bindings by name (NU_BIND_POINTS -> "POINTS").
BINDING = {name[len("NU_BIND_"):]: value for name, value in CONSTANTS.items() if name.startswith("NU_BIND_")}


class HemisphereKernel:
    """The kernel at one resolution and coverage mode; each run compiles (once) and uses the
    variant its materials need, as the engine does: NU_TRANSMITTANCE only for see-through kinds."""

    def __init__(self, ctx: moderngl.Context, res: int = 32, coverage: str = "area",
                 lod_pixels: float = DEFAULT_LOD_PIXELS, record_cut: bool = True,
                 max_groups: int = CONSTANTS["NU_KERNEL_GROUPS"], sharp_emitters: bool = False,
                 texel_tables: bool = True, sun_light: bool = True):
        """`record_cut`: one walk per view, the later passes reading the record (gi::KernelConfig);
        False: every pass walks again, the kernel's path for a cut too large to record.
        `sharp_emitters`: emitters shaded from samples below the pixel lattice (NU_SHARP_EMITTERS,
        gi::KernelConfig::sharp_emitters; shaders/gi/sharp_emitters.glsl).
        `max_groups`: workgroups per dispatch at most (the engine's NU_KERNEL_GROUPS).
        `texel_tables`: the tables read as buffer textures and the winner table as an image
        (NU_TEXEL_TABLES, gi::KernelConfig::texel_tables: the engine's choice, cheaper on llvmpipe);
        False: every table a storage buffer, the same bits.
        `sun_light`: a flat scene's suns light its points through the sun pass (sun_light.py) and
        the views leave them out (u_sun_count, gi::KernelConfig::sun_light, what `nusselt
        irradiance` does); False: the views draw the suns (`--suns-in-views`)."""
        self.ctx = ctx
        self.res = res
        self.coverage = coverage
        self.lod_pixels = lod_pixels
        self.cut_slots = CONSTANTS["NU_CUT_SLOTS_PER_THREAD"] if record_cut else 0
        self.max_groups = max_groups
        self.sharp_emitters = sharp_emitters
        self.texel_tables = texel_tables
        self.sun_light = sun_light
        self._sun_pass: SunLightPass | None = None
        self._sun_texels: bt.BufferTexture | None = None
        # Texture units of the kernel's samplers (NU_TEXEL_TABLES), and the winner table's view.
        units = [unit for unit, _, _ in TEXEL_TABLES] + [WINNER_UNIT]
        self._texels = {unit: bt.BufferTexture() for unit in units} if texel_tables else {}
        self.occluder_rows = CONSTANTS["NU_SHARP_OCCLUDERS"] if sharp_emitters else 0  # NU_SHARP_OCCLUDER_ROWS
        self._variants: dict[bool, moderngl.ComputeShader] = {}
        self._cut_table: moderngl.Buffer | None = None
        self._winner_table: moderngl.Buffer | None = None
        self._two_sided: moderngl.ComputeShader | None = None
        self.shader = self.variant(False)

    def variant(self, transmittance: bool) -> moderngl.ComputeShader:
        if transmittance not in self._variants:
            self._variants[transmittance] = compile_compute(
                self.ctx, "gi/hemisphere_view.comp",
                {"NU_VIEW_RES": str(self.res), "NU_COVERAGE": COVERAGE_MODES[self.coverage],
                 "NU_TRANSMITTANCE": str(int(transmittance)), "NU_SHARP_EMITTERS": str(int(self.sharp_emitters)),
                 "NU_TEXEL_TABLES": str(int(self.texel_tables))})
        return self._variants[transmittance]

    def cut_table(self, groups: int) -> moderngl.Buffer:
        """The scratch table of recorded cuts for `groups` workgroups (the record, then as many
        entries for the shade pass's list, then, with sharp emitters, one per occluder, each):
        kept and grown like gi::HemisphereKernel's, never cleared (the kernel writes every entry
        before it reads it)."""
        entries = 2 * CONSTANTS["NU_VIEW_THREADS"] * max(1, self.cut_slots) + self.occluder_rows
        size = groups * entries * GPU_CUT_ENTRY.itemsize
        self._cut_table = _grown(self.ctx, self._cut_table, size)
        return self._cut_table

    def winner_table(self, groups: int) -> moderngl.Buffer:
        """The scratch table of the pixels' winners (binding 16: NU_WINNER_VEC4S vec4 per workgroup
        and disk pixel, then, with sharp emitters, as many per occluder), kept and grown the same way."""
        rows = CONSTANTS[f"NU_DISK_PIXELS_{self.res}"] + self.occluder_rows
        size = groups * rows * CONSTANTS["NU_WINNER_VEC4S"] * 16
        self._winner_table = _grown(self.ctx, self._winner_table, size)
        return self._winner_table

    def two_sided_pass(self) -> moderngl.ComputeShader:
        """shaders/gi/two_sided.comp: each side of a card sends out Le + albedo / pi * (E_this_side +
        transmission * E_other_side), after a pass (gi::TwoSidedPass)."""
        if self._two_sided is None:
            self._two_sided = compile_compute(self.ctx, "gi/two_sided.comp")
        return self._two_sided

    def release(self):
        if self._two_sided is not None:
            self._two_sided.release()
        if self._sun_pass is not None:
            self._sun_pass.release()
        if self._sun_texels is not None:
            self._sun_texels.release()
        for shader in self._variants.values():
            shader.release()
        for table in (self._cut_table, self._winner_table):
            if table is not None:
                table.release()
        for view in self._texels.values():
            view.release()

    def run(self, scene: Scene, radiance_in: np.ndarray, views: np.ndarray | None = None,
            background=(0.0, 0.0, 0.0), origin_offset: float = DEFAULT_ORIGIN_OFFSET,
            chunk: int = 4096, nudges: np.ndarray | None = None) -> ViewResult:
        """Renders `views` (default: every point) of a harness scene: one LOD level holding every
        triangle, no children, so the walk draws them all. `nudges` (points x 3, world space)
        moves each view origin into the point's own triangles, as the engine's flattener does
        for edge points; the harness's scenes default to none."""
        triangles = scene.gpu_triangles()
        roots = walk_ranges(0, len(triangles), 0)
        levels = np.zeros(1, dtype=GPU_LOD_LEVEL)
        levels["triangle_count"] = len(triangles)
        return self.run_tables(scene.gpu_points(), triangles, scene.gpu_materials(), radiance_in, views, background,
                               origin_offset, chunk, nudges, np.zeros(len(triangles), dtype=GPU_CHILD_RANGE), levels,
                               np.array(roots, dtype=np.uint32).reshape(-1, 2))  # one mixed group: every root

    def run_flat(self, flat, radiance_in: np.ndarray, views=None, lod: bool = True,
                 origin_offset: float = DEFAULT_ORIGIN_OFFSET, chunk: int = 4096,
                 radiance_refinement: bool = True, roots: tuple[np.ndarray, int] | None = None) -> ViewResult:
        """Renders views of an engine-flattened scene (flat_scene.FlatScene), with its LOD
        levels, view hierarchy, nudges and background, as `nusselt irradiance` does: flat patches
        refine by the radiance the views read (`radiance_refinement`; False: `--static-patches`).
        `roots`: where the walks start, and how many of them are see-through (default
        flat.lod_roots(lod))."""
        roots, see_through = flat.lod_roots(lod) if roots is None else roots
        children = refine_by_radiance(flat, radiance_in) if radiance_refinement else flat.children
        sun_light = None
        if self.sun_light and len(flat.suns):
            if self._sun_pass is None:
                self._sun_pass = SunLightPass(self.ctx)
            rendered = np.arange(len(flat.points), dtype=np.uint32) if views is None else np.asarray(views, np.uint32)
            sun_light = self._sun_pass.run(flat, with_other_sides(flat.points, rendered), origin_offset)
        return self.run_tables(flat.points, flat.triangles, flat.materials, radiance_in, views, flat.background,
                               origin_offset, chunk, flat.nudges, children, flat.levels, roots, see_through,
                               flat.nodes, sun_light, flat.suns["material"] if sun_light is not None else None)

    def run_tables(self, points, triangles, materials, radiance_in, views, background, origin_offset, chunk,
                   nudges, children, levels, roots, see_through_roots: int | None = None,
                   nodes: np.ndarray | None = None, sun_light: np.ndarray | None = None,
                   sun_materials: np.ndarray | None = None) -> ViewResult:
        """`see_through_roots`: how many of the first roots hold the see-through materials (the
        only ones the see-through passes walk); default all. `nodes`: the view hierarchy
        (GPU_CLUSTER_NODE) that roots of level NU_NODE_LEVEL enter. `sun_light`: (points, 4)
        float32, the sun pass's E, which the kernel adds where its views leave out the triangles
        of `sun_materials` (u_sun_count; at most NU_MAX_SUNS). The other side of a two-sided
        view is rendered too (its radiance needs both), as the engine's solver does; the stats
        are the views' asked for."""
        count = len(points)
        views = np.arange(count, dtype=np.uint32) if views is None else np.asarray(views, dtype=np.uint32)
        asked = len(views)
        views = with_other_sides(points, views)
        radiance4 = np.zeros((count, 4), dtype=np.float32)
        radiance4[:, :3] = radiance_in
        nudge4 = np.zeros((count, 4), dtype=np.float32)
        if nudges is not None:
            nudge4[:, :3] = nudges

        def table(a):  # a zero-sized SSBO cannot be bound
            return a if len(a) else np.zeros(1, a.dtype)

        # Storage-buffer binding -> buffer (12, the capture variant's, unused here): the tables, then
        # the outputs (irradiance, radiance), zeroed, and the stats.
        at = BINDING  # by name
        tables = {at["POINTS"]: points, at["TRIANGLES"]: table(triangles), at["MATERIALS"]: table(materials),
                  at["RADIANCE_IN"]: radiance4, at["VIEWS"]: views, at["NUDGES"]: nudge4, at["CHILDREN"]: table(children),
                  at["LEVELS"]: table(levels), at["ROOTS"]: table(np.ascontiguousarray(roots, dtype=np.uint32)),
                  at["NODES"]: table(np.zeros(0, GPU_CLUSTER_NODE) if nodes is None else nodes)}
        outputs = {at["IRRADIANCE_OUT"]: 16 * count, at["RADIANCE_OUT"]: 16 * count}
        # The stats as never rendered (NU_VIEW_UNRENDERED): every view the kernel renders overwrites its row.
        stat_words = GPU_VIEW_STATS.itemsize * max(1, len(views)) // 4
        tables[at["STATS"]] = np.full(stat_words, CONSTANTS["NU_VIEW_UNRENDERED"], dtype=np.uint32)
        buffers = {binding: storage_buffer(self.ctx, a, binding=binding) for binding, a in tables.items()}
        buffers.update({binding: storage_buffer(self.ctx, nbytes=size, binding=binding)
                        for binding, size in outputs.items()})
        # The recorded cuts: one per workgroup, each looping over its share of a dispatch's views,
        # at most NU_MAX_VIEWS_PER_GROUP of them, one at R = 64 (gi::max_views_per_group: an R = 64
        # view whose lists overflow may take most of llvmpipe's loop budget alone).
        groups = max(1, min(chunk, len(views), self.max_groups))
        chunk = min(chunk, groups * (1 if self.res == 64 else CONSTANTS["NU_MAX_VIEWS_PER_GROUP"]))
        cut_table = self.cut_table(groups)
        cut_table.bind_to_storage_buffer(at["CUTS"])
        cut_table.bind_to_storage_buffer(at["VIEW_COUNT"])  # unread: the view count is a uniform here
        winners = self.winner_table(groups)
        winners.bind_to_storage_buffer(at["WINNERS"])
        if self.texel_tables:  # the same units and formats as gi::HemisphereKernel::bind and bind_scratch
            bt.texture_fetch_barrier()
            for unit, binding, texel_format in TEXEL_TABLES:
                self._texels[unit].bind(unit, buffers[binding], texel_format)
            self._texels[WINNER_UNIT].bind(WINNER_UNIT, winners, bt.GL_RGBA32F)
            self._texels[WINNER_UNIT].bind_image(CONSTANTS["NU_IMAGE_WINNERS"], bt.GL_RGBA32F)
        shader = self.variant(uses_transmittance(materials))
        shader["u_sun_count"] = 0  # none left out unless below (a program keeps its uniforms)
        if sun_light is not None:  # gi::HemisphereKernel::bind's sun_light part
            if len(sun_materials) > CONSTANTS["NU_MAX_SUNS"]:
                raise ValueError(f"{len(sun_materials)} suns: the kernel leaves out at most {CONSTANTS['NU_MAX_SUNS']}")
            buffers["SUN_LIGHT"] = storage_buffer(self.ctx, np.ascontiguousarray(sun_light, dtype=np.float32))
            if self._sun_texels is None:
                self._sun_texels = bt.BufferTexture()
            bt.texture_fetch_barrier()
            self._sun_texels.bind(CONSTANTS["NU_UNIT_SUN_LIGHT"], buffers["SUN_LIGHT"], bt.GL_RGBA32F)
            shader["u_sun_materials"] = tuple(int(m) for m in sun_materials) + (0,) * (4 - len(sun_materials))
            shader["u_sun_count"] = len(sun_materials)
        shader["u_root_count"] = len(roots) if len(triangles) else 0
        if "u_see_through_root_count" in shader:  # the plain variant has no see-through passes
            shader["u_see_through_root_count"] = (len(roots) if see_through_roots is None else see_through_roots) \
                if len(triangles) else 0
        shader["u_background"] = tuple(float(x) for x in np.broadcast_to(background, 3))
        shader["u_origin_offset"] = origin_offset
        shader["u_lod_scale"] = min(self.res, CONSTANTS["NU_LOD_FINEST_CUT_RES"]) / 32 / self.lod_pixels  # gi::lod_scale
        shader["u_cut_slots"] = self.cut_slots
        shader["u_view_count_slot"] = -1
        for base in range(0, len(views), chunk):
            shader["u_view_base"] = base
            shader["u_view_count"] = min(chunk, len(views) - base)
            shader.run(min(groups, len(views) - base))
        flags = points["flags"]
        if len(views) and ((flags & (CONSTANTS["NU_SIDE_FRONT"] | CONSTANTS["NU_SIDE_BACK"])) != 0).any():
            two_sided = self.two_sided_pass()  # the kernel's bindings 0, 2, 4, 5 and 6
            two_sided["u_view_base"] = 0
            two_sided["u_view_count"] = len(views)
            group = CONSTANTS["NU_SCHEDULE_GROUP"]
            self.ctx.memory_barrier()  # the kernel's writes, before this pass reads them
            two_sided.run((len(views) + group - 1) // group)
            self.ctx.memory_barrier()
        irradiance = read_array(buffers[at["IRRADIANCE_OUT"]], np.float32, (count, 4))[:, :3]
        radiance = read_array(buffers[at["RADIANCE_OUT"]], np.float32, (count, 4))[:, :3]
        stats = read_array(buffers[at["STATS"]], GPU_VIEW_STATS)[:asked]
        for b in buffers.values():
            b.release()
        cut = np.flatnonzero(stats["loops_cut"])
        if len(cut):  # NU_LOOP_PROBE_TRIPS, NU_VIEW_UNRENDERED in gpu_layout.h: it lost triangles and pixels
            raise RuntimeError(f"the GL driver ended the loops of {len(cut)} of {asked} views early or skipped them "
                               f"(point {views[cut[0]]} first): llvmpipe stops a shader's loops after 65,535 "
                               "iterations in all; render them with LOD on")
        return ViewResult(irradiance, radiance, stats)

    def bounce(self, scene: Scene, bounces: int, **options) -> tuple[ViewResult, list[float]]:
        """Jacobi iteration: pass k renders the radiance of pass k-1 (pass 0 sees emitters only).
        Returns the last pass and the relative change of the radiance per pass."""
        radiance = scene.emission()
        changes = []
        result = None
        for _ in range(bounces + 1):
            result = self.run(scene, radiance, **options)
            new = result.radiance.astype(np.float64)
            changes.append(float(np.abs(new - radiance).sum() / max(np.abs(new).sum(), 1e-30)))
            radiance = new
        return result, changes
