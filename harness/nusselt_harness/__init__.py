"""Nusselt's headless shader harness: runs the engine's own GLSL files through moderngl on an
EGL context and moves numpy arrays in and out of shader storage buffers.

The loader (shader_source) follows exactly the rules of engine/gl/shader_source.h; the test
suite checks that both produce byte-identical text.
"""
from .paths import REPO_ROOT, SHADER_ROOT
from .shader_source import ExpandedShader, ShaderError, expand_shader, map_log_to_files
from .gl import GLVersionError, compile_compute, create_context, require_no_error
from .buffers import read_array, storage_buffer
from .hemisphere import HemisphereKernel, ViewResult
from .scene import Scene

__all__ = [
    "REPO_ROOT", "SHADER_ROOT", "ExpandedShader", "ShaderError", "expand_shader", "map_log_to_files",
    "GLVersionError", "compile_compute", "create_context", "require_no_error", "read_array",
    "storage_buffer", "HemisphereKernel", "ViewResult", "Scene",
]
