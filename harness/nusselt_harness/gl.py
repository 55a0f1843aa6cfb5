"""moderngl contexts on EGL (GL 4.3 core is the baseline: a lower version is an error, never a
skip) and compute shaders loaded from the shader tree by the Nusselt loader."""
from __future__ import annotations

import re
from pathlib import Path
from typing import Mapping

import moderngl

from .paths import SHADER_ROOT
from .shader_source import ShaderError, expand_shader, map_log_to_files

REQUIRED_VERSION = 430
_MODERNGL_INCLUDE = re.compile(r'#include\s+"([^"]+)"')


class GLVersionError(RuntimeError):
    """The EGL context offers less than OpenGL 4.3 core."""


def create_context() -> moderngl.Context:
    """A standalone headless context on EGL (Mesa's surfaceless platform or a GPU's device)."""
    try:
        ctx = moderngl.create_standalone_context(require=REQUIRED_VERSION, backend="egl")
    except Exception as error:  # moderngl raises plain Exception for a too-low version
        raise GLVersionError(f"no OpenGL {REQUIRED_VERSION // 100}.{REQUIRED_VERSION % 100 // 10} core "
                             f"context on EGL: {error}") from error
    if ctx.version_code < REQUIRED_VERSION:
        raise GLVersionError(f"EGL context is OpenGL {ctx.version_code}, below {REQUIRED_VERSION}")
    return ctx


def require_no_error(ctx: moderngl.Context, where: str) -> None:
    """Raises if the context has a pending GL error (moderngl reports it as a string)."""
    error = ctx.error
    if error != "GL_NO_ERROR":
        raise AssertionError(f"GL error {where}: {error}")


_parking: dict[int, moderngl.Framebuffer] = {}


def park_framebuffer(ctx: moderngl.Context) -> None:
    """Binds a 1 x 1 framebuffer that lives as long as the context. Call it before releasing a
    framebuffer that is bound: moderngl rebinds the last bound framebuffer whenever it makes a
    new one, and a released one would raise GL_INVALID_OPERATION there (headless contexts have
    no default framebuffer to fall back to)."""
    if id(ctx) not in _parking:
        _parking[id(ctx)] = ctx.framebuffer(color_attachments=[ctx.texture((1, 1), 4)])
    _parking[id(ctx)].use()


def compile_compute(ctx: moderngl.Context, name: str, defines: Mapping[str, str] | None = None,
                    root: Path | str = SHADER_ROOT) -> moderngl.ComputeShader:
    """Compiles shaders/<name> as the engine does; errors name the real file and line."""
    shader = expand_shader(root, name, defines)
    # moderngl rewrites any `#include "..."` it finds, comments included, from ctx.includes;
    # after expansion there must be none left, or it would silently change the source.
    if leftover := _MODERNGL_INCLUDE.search(shader.text):
        raise ShaderError(f"shader {name}: expanded text still contains {leftover.group(0)!r} "
                          "(in a comment?), which moderngl would rewrite")
    try:
        return ctx.compute_shader(shader.text)
    except moderngl.Error as error:
        raise ShaderError(f"shader {name} failed to compile:\n{map_log_to_files(str(error), shader)}") from None
