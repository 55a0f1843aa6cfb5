"""numpy mirrors of the std430 structs in shaders/gpu_layout.h (sizes checked on import; the
driver's offsets are checked by `nusselt selftest` and the C++ tests)."""
import numpy as np

GPU_POINT = np.dtype([("position", "<f4", 3), ("material", "<u4"), ("normal", "<f4", 3), ("flags", "<u4")])
GPU_MATERIAL = np.dtype([("albedo", "<f4", 3), ("kind", "<u4"), ("emission", "<f4", 3), ("param", "<f4")])
GPU_TRIANGLE = np.dtype([("a", "<u4"), ("b", "<u4"), ("c", "<u4"), ("material", "<u4")])
GPU_VIEW_STATS = np.dtype([("triangles_visited", "<u4"), ("triangles_rasterized", "<u4"),
                           ("queue_overflows", "<u4"), ("reserved", "<u4")])

assert GPU_POINT.itemsize == 32 and GPU_MATERIAL.itemsize == 32
GPU_LOD_LEVEL = np.dtype([("first_triangle", "<u4"), ("triangle_count", "<u4"), ("distance_threshold", "<f4"),
                          ("geometric_error", "<f4")])
GPU_CHILD_RANGE = np.dtype([("first", "<u4"), ("count", "<u4")])
assert GPU_LOD_LEVEL.itemsize == 16 and GPU_CHILD_RANGE.itemsize == 8
assert GPU_TRIANGLE.itemsize == 16 and GPU_VIEW_STATS.itemsize == 16

VIEW_RESOLUTIONS = (8, 16, 32, 64)


def disk_pixel_count(res: int) -> int:
    """Pixel centres inside the unit disk of a res x res view (exact integer test)."""
    k = 2 * np.arange(res) + 1 - res
    return int(np.count_nonzero(k[:, None] ** 2 + k[None, :] ** 2 < res * res))


def disk_directions(res: int) -> np.ndarray:
    """View-space directions of the disk pixels, row by row (float64), shape (N_disk, 3)."""
    k = (2 * np.arange(res) + 1 - res) / res
    x, y = np.meshgrid(k, k, indexing="xy")
    inside = x * x + y * y < 1.0
    x, y = x[inside], y[inside]
    return np.stack([x, y, np.sqrt(1.0 - x * x - y * y)], axis=1)
