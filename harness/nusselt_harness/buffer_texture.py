"""Buffer textures over moderngl buffers: the kernel's tables read with texelFetch and its winner
table read and written as an image (NU_TEXEL_TABLES), as the engine binds them
(engine/gl/buffer_texture.h, gi::HemisphereKernel::bind).

moderngl has no buffer textures, so the few GL entry points they need are called directly, on
the context current in this thread (moderngl's), through eglGetProcAddress: Mesa's EGL hands out
every core entry point that way (EGL_KHR_get_all_proc_addresses). PyOpenGL would do the same but
chooses its platform once per process, before it is imported, which a library cannot promise.
"""
from __future__ import annotations

import ctypes
import ctypes.util

import moderngl

# GL enums (glcorearb.h).
GL_TEXTURE0 = 0x84C0
GL_TEXTURE_BUFFER = 0x8C2A
GL_MAX_TEXTURE_BUFFER_SIZE = 0x8C2B
GL_READ_WRITE = 0x88BA
GL_TEXTURE_FETCH_BARRIER_BIT = 0x00000008
GL_R32F = 0x822E
GL_RG32UI = 0x823C
GL_RGB32UI = 0x8D71
GL_RGBA32F = 0x8814
GL_RGBA32UI = 0x8D70
# Bytes per texel of each format the kernel reads.
TEXEL_BYTES = {GL_R32F: 4, GL_RG32UI: 8, GL_RGB32UI: 12, GL_RGBA32F: 16, GL_RGBA32UI: 16}

_u, _i, _b = ctypes.c_uint, ctypes.c_int, ctypes.c_ubyte
_SIGNATURES = {
    "glGenTextures": (_i, ctypes.POINTER(_u)),
    "glDeleteTextures": (_i, ctypes.POINTER(_u)),
    "glActiveTexture": (_u,),
    "glBindTexture": (_u, _u),
    "glTexBuffer": (_u, _u, _u),
    "glBindImageTexture": (_u, _u, _i, _b, _i, _u, _u),
    "glMemoryBarrier": (_u,),
    "glGetIntegerv": (_u, ctypes.POINTER(_i)),
}


class _GL:
    """The entry points above, looked up once."""

    def __init__(self):
        name = ctypes.util.find_library("EGL") or "libEGL.so.1"
        egl = ctypes.CDLL(name)
        egl.eglGetProcAddress.restype = ctypes.c_void_p
        egl.eglGetProcAddress.argtypes = [ctypes.c_char_p]
        for function, arguments in _SIGNATURES.items():
            address = egl.eglGetProcAddress(function.encode())
            if not address:
                raise RuntimeError(f"{name} offers no {function}")
            setattr(self, function, ctypes.CFUNCTYPE(None, *arguments)(address))


_gl: _GL | None = None


def gl() -> _GL:
    global _gl
    if _gl is None:
        _gl = _GL()
    return _gl


def texture_fetch_barrier() -> None:
    """Makes storage-buffer writes of earlier dispatches visible to texel fetches."""
    gl().glMemoryBarrier(GL_TEXTURE_FETCH_BARRIER_BIT)


class BufferTexture:
    """One GL_TEXTURE_BUFFER name, viewing a buffer's bytes as texels of one format."""

    def __init__(self):
        name = _u(0)
        gl().glGenTextures(1, ctypes.byref(name))
        self.id = name.value

    def bind(self, unit: int, buffer: moderngl.Buffer, format: int) -> None:
        """Views `buffer` as texels of `format` and binds the view to texture unit `unit`.
        Raises ValueError for a buffer that is not a whole number of texels or passes the GL's limit."""
        texel = TEXEL_BYTES[format]
        if buffer.size % texel:
            raise ValueError(f"a buffer of {buffer.size} bytes is not a whole number of {texel}-byte texels")
        most = _i(0)
        gl().glGetIntegerv(GL_MAX_TEXTURE_BUFFER_SIZE, ctypes.byref(most))
        if buffer.size // texel > most.value:
            raise ValueError(f"a table of {buffer.size // texel} texels passes this GL's texture buffer limit "
                             f"of {most.value}")
        g = gl()
        g.glActiveTexture(GL_TEXTURE0 + unit)
        g.glBindTexture(GL_TEXTURE_BUFFER, self.id)
        g.glTexBuffer(GL_TEXTURE_BUFFER, format, buffer.glo)
        g.glActiveTexture(GL_TEXTURE0)

    def bind_image(self, unit: int, format: int) -> None:
        """Binds the view (after bind) to image unit `unit` for reading and writing."""
        gl().glBindImageTexture(unit, self.id, 0, 0, 0, GL_READ_WRITE, format)

    def release(self) -> None:
        if self.id:
            name = _u(self.id)
            gl().glDeleteTextures(1, ctypes.byref(name))
            self.id = 0
