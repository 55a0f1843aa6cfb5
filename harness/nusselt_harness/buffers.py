"""numpy arrays in and out of shader storage buffers."""
from __future__ import annotations

import moderngl
import numpy as np


def storage_buffer(ctx: moderngl.Context, array: np.ndarray | None = None, *, nbytes: int | None = None,
                   binding: int | None = None) -> moderngl.Buffer:
    """A buffer holding `array`'s bytes (C order), or `nbytes` zeros; bound to `binding` if given."""
    if array is not None:
        buffer = ctx.buffer(np.ascontiguousarray(array).tobytes())
    else:
        if not nbytes:
            raise ValueError("storage_buffer needs an array or a positive nbytes")
        buffer = ctx.buffer(reserve=nbytes)
        buffer.clear()
    if binding is not None:
        buffer.bind_to_storage_buffer(binding)
    return buffer


def read_array(buffer: moderngl.Buffer, dtype, shape=None) -> np.ndarray:
    """The buffer's contents as a new numpy array of `dtype` (and `shape`, if given)."""
    array = np.frombuffer(buffer.read(), dtype=dtype).copy()
    return array.reshape(shape) if shape is not None else array
