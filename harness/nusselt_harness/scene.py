"""Small scenes built in numpy for kernel tests: meshes with per-point normals and materials.
The full scene graph and file formats live in the engine; this is the harness's direct way to
fill the kernel's buffers."""
from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from .layout import CONSTANTS, GPU_MATERIAL, GPU_POINT, GPU_TRIANGLE

# Material kinds by scene-file name (NU_MATERIAL_* in shaders/gpu_layout.h).
MATERIAL_KINDS = {name: CONSTANTS[f"NU_MATERIAL_{name.upper()}"]
                  for name in ("diffuse", "card", "transparent", "cloud", "atmosphere")}


@dataclass
class Material:
    albedo: tuple = (0.0, 0.0, 0.0)
    emission: tuple = (0.0, 0.0, 0.0)
    kind: str = "diffuse"
    param: float = 0.0  # card: transmission, transparent: opacity, cloud/atmosphere: extinction per metre


@dataclass
class Scene:
    positions: list = field(default_factory=list)
    normals: list = field(default_factory=list)
    point_materials: list = field(default_factory=list)
    triangles: list = field(default_factory=list)
    materials: list = field(default_factory=list)
    point_flags: list = field(default_factory=list)  # GpuPoint.flags: NU_SIDE_FRONT / NU_SIDE_BACK or 0

    def material(self, albedo=(0, 0, 0), emission=(0, 0, 0), kind: str = "diffuse", param: float = 0.0) -> int:
        self.materials.append(Material(tuple(np.broadcast_to(albedo, 3)), tuple(np.broadcast_to(emission, 3)),
                                       kind, float(param)))
        return len(self.materials) - 1

    def add_mesh(self, positions, normals, triangles, material: int) -> np.ndarray:
        """Adds a mesh; returns the indices its points got. A card's points are two-sided, as the
        engine's flattener makes them (scene/flatten.h): each is followed by its back, the same
        position with the opposite normal, and the indices returned are the fronts'."""
        base = sum(len(p) for p in self.positions)
        positions = np.asarray(positions, dtype=np.float64).reshape(-1, 3)
        normals = np.asarray(normals, dtype=np.float64).reshape(-1, 3)
        triangles = np.asarray(triangles, dtype=np.int64).reshape(-1, 3)
        two_sided = self.materials[material].kind == "card"
        sides = 2 if two_sided else 1
        if two_sided:
            positions = np.repeat(positions, 2, axis=0)
            normals = np.repeat(normals, 2, axis=0) * np.tile([[1.0], [-1.0]], (len(normals), 1))
            triangles = triangles * 2
            flags = np.tile(np.array([CONSTANTS["NU_SIDE_FRONT"], CONSTANTS["NU_SIDE_BACK"]], dtype=np.uint32),
                            len(positions) // 2)
        else:
            flags = np.zeros(len(positions), dtype=np.uint32)
        self.positions.append(positions)
        self.normals.append(normals)
        self.point_materials.append(np.full(len(positions), material, dtype=np.uint32))
        self.point_flags.append(flags)
        self.triangles.append(triangles + base)
        return np.arange(base, base + len(positions), sides)

    # ---- arrays ---------------------------------------------------------------------------
    @property
    def point_positions(self) -> np.ndarray:
        return np.concatenate(self.positions) if self.positions else np.zeros((0, 3))

    @property
    def point_normals(self) -> np.ndarray:
        return np.concatenate(self.normals) if self.normals else np.zeros((0, 3))

    @property
    def triangle_indices(self) -> np.ndarray:
        return np.concatenate(self.triangles) if self.triangles else np.zeros((0, 3), dtype=np.int64)

    def gpu_points(self) -> np.ndarray:
        points = np.zeros(len(self.point_positions), dtype=GPU_POINT)
        points["position"] = self.point_positions
        points["normal"] = self.point_normals
        points["material"] = np.concatenate(self.point_materials)
        points["flags"] = np.concatenate(self.point_flags)
        return points

    def gpu_triangles(self) -> np.ndarray:
        tris = self.triangle_indices
        out = np.zeros(len(tris), dtype=GPU_TRIANGLE)
        out["a"], out["b"], out["c"] = tris[:, 0], tris[:, 1], tris[:, 2]
        out["material"] = np.concatenate(self.point_materials)[tris[:, 0]] if len(tris) else []
        return out

    def gpu_materials(self) -> np.ndarray:
        out = np.zeros(max(1, len(self.materials)), dtype=GPU_MATERIAL)
        for i, m in enumerate(self.materials):
            out[i]["albedo"], out[i]["emission"] = m.albedo, m.emission
            out[i]["kind"], out[i]["param"] = MATERIAL_KINDS[m.kind], m.param
        return out

    def emission(self) -> np.ndarray:
        """Per-point emitted radiance Le, shape (points, 3)."""
        table = np.array([m.emission for m in self.materials] or [(0, 0, 0)], dtype=np.float64)
        return table[np.concatenate(self.point_materials)]


# ---- generators (front side counter-clockwise, normals towards the front) -----------------------
def frame(normal):
    n = np.asarray(normal, dtype=np.float64)
    n = n / np.linalg.norm(n)
    helper = np.array([1.0, 0, 0]) if abs(n[0]) < 0.9 else np.array([0, 1.0, 0])
    u = np.cross(helper, n)
    u /= np.linalg.norm(u)
    return u, np.cross(n, u), n


def disk(center, normal, radius, segments=64):
    """A triangle fan: a regular `segments`-gon of circumradius `radius` facing `normal`."""
    u, v, n = frame(normal)
    angles = 2 * np.pi * np.arange(segments) / segments
    rim = np.asarray(center) + radius * (np.cos(angles)[:, None] * u + np.sin(angles)[:, None] * v)
    positions = np.vstack([center, rim])
    tris = [(0, 1 + i, 1 + (i + 1) % segments) for i in range(segments)]
    return positions, np.tile(n, (len(positions), 1)), np.array(tris)


def grid(center, normal, size, cells):
    """A square of side `size` facing `normal`, split into cells x cells quads (two triangles each)."""
    u, v, n = frame(normal)
    s = (np.arange(cells + 1) / cells - 0.5) * size
    a, b = np.meshgrid(s, s, indexing="ij")
    positions = np.asarray(center) + a.reshape(-1, 1) * u + b.reshape(-1, 1) * v
    idx = lambda i, j: i * (cells + 1) + j
    tris = []
    for i in range(cells):
        for j in range(cells):
            tris += [(idx(i, j), idx(i + 1, j), idx(i + 1, j + 1)), (idx(i, j), idx(i + 1, j + 1), idx(i, j + 1))]
    return positions, np.tile(n, (len(positions), 1)), np.array(tris)


def weld(parts):
    """Merges meshes into one whose coincident points are shared, with area-weighted averaged
    normals: a closed surface then has no seams, and a point on a crease looks along the
    bisector, into the enclosure."""
    positions = np.vstack([p for p, _, _ in parts])
    offsets = np.cumsum([0] + [len(p) for p, _, _ in parts])[:-1]
    tris = np.vstack([t + o for (_, _, t), o in zip(parts, offsets)])
    keys = np.round(positions, 9)
    unique, inverse = np.unique(keys, axis=0, return_inverse=True)
    inverse = inverse.reshape(-1)
    merged = np.zeros_like(unique)
    merged[inverse] = positions
    tris = inverse[tris]
    face = np.cross(merged[tris[:, 1]] - merged[tris[:, 0]], merged[tris[:, 2]] - merged[tris[:, 0]])
    normals = np.zeros_like(merged)
    for k in range(3):
        np.add.at(normals, tris[:, k], face)
    normals /= np.linalg.norm(normals, axis=1, keepdims=True)
    return merged, normals, tris


def inward_box(size, cells):
    """A closed axis-aligned cube centred at the origin, facing inwards, points shared along
    edges and corners (normals averaged there)."""
    parts = []
    for axis in range(3):
        for sign in (-1.0, 1.0):
            normal = np.zeros(3)
            normal[axis] = -sign
            parts.append(grid(-normal * size / 2, normal, size, cells))
    return weld(parts)


def box(lo, hi, cells):
    """A closed axis-aligned box from corner `lo` to `hi` facing outwards (a volume's boundary),
    each face split into cells x cells quads, points shared along edges and corners."""
    lo, hi = np.asarray(lo, dtype=np.float64), np.asarray(hi, dtype=np.float64)
    parts = []
    for axis in range(3):
        u, v = (axis + 1) % 3, (axis + 2) % 3
        s = np.arange(cells + 1) / cells
        a, b = np.meshgrid(s, s, indexing="ij")
        for side in (0, 1):
            positions = np.zeros((len(a.reshape(-1)), 3))
            positions[:, axis] = hi[axis] if side else lo[axis]
            positions[:, u] = lo[u] + a.reshape(-1) * (hi[u] - lo[u])
            positions[:, v] = lo[v] + b.reshape(-1) * (hi[v] - lo[v])
            normal = np.zeros(3)
            normal[axis] = 1.0 if side else -1.0
            idx = lambda i, j: i * (cells + 1) + j
            tris = []
            for i in range(cells):
                for j in range(cells):
                    tris += [(idx(i, j), idx(i + 1, j), idx(i + 1, j + 1)), (idx(i, j), idx(i + 1, j + 1), idx(i, j + 1))]
            tris = np.array(tris)
            if not side:  # (u, v, axis) is right-handed: counter-clockwise seen from +axis
                tris = tris[:, [0, 2, 1]]
            parts.append((positions, np.tile(normal, (len(positions), 1)), tris))
    return weld(parts)


def uv_sphere(center, radius, rings, segments, inward=False):
    """A latitude-longitude sphere with smooth normals (outward, or inward for enclosures)."""
    theta = np.pi * np.arange(rings + 1) / rings
    phi = 2 * np.pi * np.arange(segments) / segments
    t, p = np.meshgrid(theta, phi, indexing="ij")
    dirs = np.stack([np.sin(t) * np.cos(p), np.cos(t), np.sin(t) * np.sin(p)], axis=-1).reshape(-1, 3)
    positions = np.asarray(center) + radius * dirs
    idx = lambda r, s: r * segments + s % segments
    tris = []
    for r in range(rings):
        for s in range(segments):
            a, b, c, d = idx(r, s), idx(r + 1, s), idx(r + 1, s + 1), idx(r, s + 1)
            if r < rings - 1:  # at the last ring b and c are the same pole point
                tris.append((a, b, c))
            if r > 0:  # at the first ring a and d are
                tris.append((a, c, d))
    tris = np.array(tris)
    # Orient every triangle outwards (or inwards): its normal along its centroid's direction.
    face = np.cross(positions[tris[:, 1]] - positions[tris[:, 0]], positions[tris[:, 2]] - positions[tris[:, 0]])
    outward = np.einsum("ij,ij->i", face, positions[tris].mean(axis=1) - np.asarray(center)) > 0
    flip = outward == inward
    tris[flip] = tris[flip][:, [0, 2, 1]]
    normals = -dirs if inward else dirs
    return positions, normals, tris
