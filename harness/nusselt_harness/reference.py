"""Independent answers for kernel tests: closed forms (docs/reference.md) and float64
numpy emulations of one hemisphere view (ray casting through the same disk pixels), for both
coverage modes of the kernel."""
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


def projected_solid_angle(a: np.ndarray, b: np.ndarray, c: np.ndarray) -> float:
    """Exact integral of cos(theta) over the directions triangle (a, b, c) (view space, +z up)
    covers above the horizon: clipped at z = 0, then Lambert's formula, in float64."""
    poly = []
    corners = [a, b, c]
    for i in range(3):
        p, q = corners[i], corners[(i + 1) % 3]
        if p[2] >= 0:
            poly.append(p)
        if (p[2] >= 0) != (q[2] >= 0):
            x = p + (q - p) * (p[2] / (p[2] - q[2]))
            x[2] = 0.0
            poly.append(x)
    if len(poly) < 3:
        return 0.0
    total = 0.0
    for i in range(len(poly)):
        u, v = poly[i], poly[(i + 1) % len(poly)]
        lu, lv = np.linalg.norm(u), np.linalg.norm(v)
        if lu == 0 or lv == 0:
            continue
        u, v = u / lu, v / lv
        w = np.cross(u, v)
        sw = np.linalg.norm(w)
        if sw > 0:
            total += np.arctan2(sw, np.dot(u, v)) * w[2] / sw
    return 0.5 * abs(total)


def _cast_view(scene: Scene, point: int, res: int, offset: float):
    """Casts one float64 ray per disk pixel: view-space triangles, directions, the hit matrix
    (pixel x triangle, ignoring depth), barycentric u, v and the nearest triangle per pixel."""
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
    # Coverage by the kernel's rule (shaders/gi/spherical_triangle.glsl): d is inside the three
    # edge planes of the cone over the triangle, and an exact zero belongs to the edge whose
    # inward normal is lexicographically positive, so that a ray through a shared edge hits
    # exactly one of its two triangles.
    volume = np.einsum("tk,tk->t", a, np.cross(b, c))
    sign = np.where(volume > 0, 1.0, -1.0)[:, None]
    edges = np.stack([np.cross(b, c), np.cross(c, a), np.cross(a, b)], axis=1) * sign[:, :, None]  # (T, 3, 3)
    owns = (edges[..., 0] > 0) | ((edges[..., 0] == 0) & ((edges[..., 1] > 0) | ((edges[..., 1] == 0) & (edges[..., 2] > 0))))
    side = np.einsum("pk,tek->pte", d, edges)
    inside = ((side > 0) | ((side == 0) & owns[None])).all(axis=2)
    hit = inside & (volume != 0)[None] & (det != 0) & (t > 0)
    t = np.where(hit, t, np.inf)
    nearest = np.argmin(t, axis=1) if tris.size else np.zeros(len(d), dtype=np.int64)
    seen = np.isfinite(t[np.arange(len(d)), nearest]) if tris.size else np.zeros(len(d), dtype=bool)
    ids = np.where(seen, nearest, -1)
    return verts, d, hit, u, v, ids


def emulate_view(scene: Scene, radiance: np.ndarray, point: int, res: int, offset: float,
                 background=(0.0, 0.0, 0.0)) -> tuple[np.ndarray, np.ndarray]:
    """Point-sampled E at `point`; also returns the triangle id per pixel (-1 for background).
    Mirrors the kernel's model: nearest hit, vertex radiance interpolated barycentrically on
    front faces, black back faces."""
    tris = scene.triangle_indices
    verts, d, hit, u, v, ids = _cast_view(scene, point, res, offset)
    seen = ids >= 0
    values = np.tile(np.asarray(background, dtype=np.float64), (len(d), 1))
    normal = np.cross(verts[:, 1] - verts[:, 0], verts[:, 2] - verts[:, 0])
    for k in np.nonzero(seen)[0]:
        tri = ids[k]
        if np.dot(normal[tri], d[k]) >= 0:
            values[k] = 0.0
            continue
        uu, vv = u[k, tri], v[k, tri]
        values[k] = (1 - uu - vv) * radiance[tris[tri, 0]] + uu * radiance[tris[tri, 1]] + vv * radiance[tris[tri, 2]]
    return np.pi * values.mean(axis=0), ids


def emulate_view_area(scene: Scene, radiance: np.ndarray, point: int, res: int, offset: float,
                      background=(0.0, 0.0, 0.0)) -> np.ndarray:
    """Area-weighted E at `point` (NU_COVERAGE_AREA, see shaders/gi/hemisphere_view.comp): each
    triangle weighs its exact projected solid angle times won / covered pixel centres; a
    triangle covering no centre is depth-tested at its centroid direction against what the four
    pixels around it show: hidden if one of them covers the direction and is in front, or if the
    one it falls in stands more than 1.5 times nearer (its plane, no nearer than its nearest
    vertex); neighbours sharing a vertex never hide it."""
    tris = scene.triangle_indices
    verts, d, hit, u, v, ids = _cast_view(scene, point, res, offset)
    n_disk = len(d)
    normal = np.cross(verts[:, 1] - verts[:, 0], verts[:, 2] - verts[:, 0])
    plane = np.einsum("tk,tk->t", normal, verts[:, 0])
    # Nearest stored pixel of a direction: its row, the column clamped into the row.
    k = (2 * np.arange(res) + 1 - res)
    inside = (k[None, :] ** 2 + k[:, None] ** 2) < res * res
    index = np.full((res, res), -1)
    index[inside] = np.arange(n_disk)

    def pixel_at(i, j):
        j = int(np.clip(j, 0, res - 1))
        row = np.nonzero(inside[j])[0]
        return index[j, int(np.clip(np.clip(i, 0, res - 1), row[0], row[-1]))]

    def hides(shown, tri, dir_, plane_rule):
        if shown < 0 or set(tris[shown]) & set(tris[tri]):
            return False
        sa, sb, sc_ = verts[shown]
        volume = np.dot(sa, np.cross(sb, sc_))
        if volume == 0 or plane[shown] == 0:
            return False
        own = plane[tri] / np.dot(normal[tri], dir_)
        in_front = plane[shown] / np.dot(normal[shown], dir_)
        if not in_front > 0:
            return False
        sign = np.sign(volume)
        covers = all(sign * np.dot(np.cross(p, q), dir_) > 0 for p, q in ((sb, sc_), (sc_, sa), (sa, sb)))
        if covers and in_front < own:
            return True
        occluder = max(in_front, np.linalg.norm(verts[shown], axis=1).min())
        return plane_rule and own > 1.5 * occluder

    def interpolate(tri, dir_):
        a, b, c = verts[tri]
        w = np.array([np.dot(np.cross(b, c), dir_), np.dot(np.cross(c, a), dir_), np.dot(np.cross(a, b), dir_)])
        w = np.maximum(w * np.sign(np.dot(a, np.cross(b, c))), 0)
        return (w / w.sum() if w.sum() > 0 else np.full(3, 1 / 3)) @ radiance[tris[tri]]

    total, taken = np.zeros(3), 0.0
    for tri in range(len(tris)):
        a, b, c = verts[tri]
        if np.dot(a, np.cross(b, c)) == 0 or plane[tri] == 0:
            continue
        area = projected_solid_angle(a, b, c) * n_disk / np.pi
        if area <= 0:
            continue
        covered = np.nonzero(hit[:, tri])[0]
        if len(covered):
            won = covered[ids[covered] == tri]
            for p in won:
                if np.dot(normal[tri], d[p]) < 0:
                    total += area / len(covered) * interpolate(tri, d[p])
            taken += area * len(won) / len(covered)
            continue
        dir_ = a / np.linalg.norm(a) + b / np.linalg.norm(b) + c / np.linalg.norm(c)
        dir_ /= np.linalg.norm(dir_)
        dir_[2] = max(dir_[2], 1e-6)
        if np.dot(normal[tri], dir_) >= 0:
            continue
        at = (dir_[:2] + 1) * 0.5 * res
        i0, j0 = int(np.floor(at[0] - 0.5)), int(np.floor(at[1] - 0.5))
        ni, nj = int(np.floor(at[0])), int(np.floor(at[1]))
        if hides(ids[pixel_at(ni, nj)], tri, dir_, True):
            continue
        if any(hides(ids[pixel_at(i0 + (k & 1), j0 + (k >> 1))], tri, dir_, False)
               for k in range(4) if (i0 + (k & 1), j0 + (k >> 1)) != (ni, nj)):
            continue
        total += area * radiance[tris[tri]].mean(axis=0)
        taken += area
    if (ids >= 0).all() and taken > 0:
        return np.pi * total / taken
    return np.pi * (total + max(0.0, n_disk - taken) * np.asarray(background, dtype=np.float64)) / n_disk
