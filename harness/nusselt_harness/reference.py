"""Independent answers for kernel tests: closed forms (DESIGN-NOTES section 7) and a float64
numpy emulation of one hemisphere view (ray casting through the same disk pixels)."""
from __future__ import annotations

import numpy as np

from .layout import disk_directions
from .scene import Scene


def view_basis(n: np.ndarray) -> np.ndarray:
    """Rows t, u, n: the same frame as shaders/gi/view_frame.glsl (Duff et al. 2017)."""
    s = 1.0 if n[2] >= 0 else -1.0
    a = -1.0 / (s + n[2])
    b = n[0] * n[1] * a
    t = np.array([1.0 + s * n[0] * n[0] * a, s * b, -s * n[0]])
    u = np.array([b, s + n[1] * n[1] * a, -n[1]])
    return np.stack([t, u, n])


def polygon_irradiance(receiver: np.ndarray, normal: np.ndarray, polygon: np.ndarray, radiance: float) -> float:
    """Irradiance at `receiver` (normal `normal`) from a planar polygon of uniform radiance,
    entirely above the receiver's horizon: Lambert's formula E = L/2 * sum(gamma_i n.g_i)."""
    v = polygon - receiver
    v /= np.linalg.norm(v, axis=1, keepdims=True)
    total = 0.0
    for i in range(len(v)):
        a, b = v[i], v[(i + 1) % len(v)]
        g = np.cross(a, b)
        gamma = np.arctan2(np.linalg.norm(g), np.dot(a, b))
        total += gamma * np.dot(normal, g / np.linalg.norm(g))
    return abs(total) * radiance / 2.0


def emulate_view(scene: Scene, radiance: np.ndarray, point: int, res: int, offset: float,
                 background=(0.0, 0.0, 0.0)) -> tuple[np.ndarray, np.ndarray]:
    """E at `point` by casting one float64 ray per disk pixel; also returns the triangle id per
    pixel (-1 for background). Mirrors the kernel's model: nearest hit, vertex radiance
    interpolated barycentrically on front faces, black back faces."""
    p = scene.point_positions[point]
    n = scene.point_normals[point] / np.linalg.norm(scene.point_normals[point])
    origin = p + n * offset
    basis = view_basis(n)
    d = disk_directions(res)  # view space
    tris = scene.triangle_indices
    verts = (scene.point_positions[tris] - origin) @ basis.T  # (T, 3, 3) view space
    a, b, c = verts[:, 0], verts[:, 1], verts[:, 2]
    e1, e2 = b - a, c - a
    h = np.cross(d[:, None, :], e2[None])                  # (P, T, 3)
    det = np.einsum("ptk,tk->pt", h, e1)
    with np.errstate(divide="ignore", invalid="ignore"):
        inv = 1.0 / det
        s = -a[None]
        u = np.einsum("tk,ptk->pt", -a, h) * inv
        q = np.cross(s, e1[None])
        v = np.einsum("pk,ptk->pt", d, q) * inv
        t = np.einsum("tk,ptk->pt", e2, q) * inv
    hit = (det != 0) & (u >= 0) & (v >= 0) & (u + v <= 1) & (t > 0)
    t = np.where(hit, t, np.inf)
    nearest = np.argmin(t, axis=1)
    seen = np.isfinite(t[np.arange(len(d)), nearest])
    ids = np.where(seen, nearest, -1)
    values = np.tile(np.asarray(background, dtype=np.float64), (len(d), 1))
    normal = np.cross(e1, e2)
    for k in np.nonzero(seen)[0]:
        tri = ids[k]
        if np.dot(normal[tri], d[k]) >= 0:
            values[k] = 0.0
            continue
        uu, vv = u[k, tri], v[k, tri]
        values[k] = (1 - uu - vv) * radiance[tris[tri, 0]] + uu * radiance[tris[tri, 1]] + vv * radiance[tris[tri, 2]]
    return np.pi * values.mean(axis=0), ids
