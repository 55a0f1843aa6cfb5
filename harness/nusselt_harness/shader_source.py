"""The Nusselt shader loader's text rules, identical to engine/gl/shader_source.h (read that
header for the rules; tests compare both implementations byte for byte)."""
from __future__ import annotations

import re
from dataclasses import dataclass, field
from pathlib import Path
from typing import Mapping

INCLUDE_LINE = re.compile(r'^[ \t]*#[ \t]*include[ \t]+"([^"]+)"[ \t]*$')
INCLUDE_LIKE = re.compile(r'^[ \t]*#[ \t]*include\b')
INCLUDE_SYSTEM = re.compile(r'^[ \t]*#[ \t]*include[ \t]*<[^>]+>[ \t]*$')
VERSION_LINE = re.compile(r'^[ \t]*#[ \t]*version\b')
DEFINE_NAME = re.compile(r'^[A-Za-z_][A-Za-z0-9_]*$')
MAX_INCLUDE_DEPTH = 64  # deepest chain of includes expanded, as the C++ loader's kMaxIncludeDepth


class ShaderError(RuntimeError):
    """A shader failed to load, compile or link; the message names file and line."""


@dataclass
class ExpandedShader:
    text: str = ""
    files: list[str] = field(default_factory=list)  # root-relative, indexed by #line source number


def _split_lines(data: bytes, name: str) -> list[str]:
    try:
        text = data.decode("utf-8").replace("\r\n", "\n")
    except UnicodeDecodeError as error:
        raise ShaderError(f"{name}: not UTF-8 text ({error})") from None
    if not text:
        return []
    lines = text.split("\n")
    if text.endswith("\n"):
        lines.pop()
    return lines


def _valid_include_path(path: str) -> bool:
    if not path or path.startswith("/") or "\\" in path or path.endswith("/"):
        return False
    return all(part not in ("", ".", "..") for part in path.split("/"))


class _Expander:
    def __init__(self, root: Path, defines: Mapping[str, str]):
        self.root = Path(root)
        self.defines = dict(sorted(defines.items()))
        self.out: list[str] = []
        self.files: list[str] = []
        self.stack: list[str] = []
        self.done: list[str] = []

    def run(self, name: str) -> ExpandedShader:
        for key, value in self.defines.items():
            if not DEFINE_NAME.match(key):
                raise ShaderError(f"{name}: invalid define name '{key}'")
            if "\r" in value or "\n" in value:
                raise ShaderError(f"{name}: the value of define {key} contains a line break")
        if not (self.root / name).is_file():
            raise ShaderError(f"{name}: cannot open shader file (shader root {self.root})")
        self.files.append(name)
        self._expand(name, 0, top=True)
        return ExpandedShader("".join(line + "\n" for line in self.out), self.files)

    def _expand(self, name: str, ident: int, top: bool) -> None:
        lines = _split_lines((self.root / name).read_bytes(), name)
        self.stack.append(name)
        for index, line in enumerate(lines):
            number = index + 1
            if top and index == 0:
                if not VERSION_LINE.match(line):
                    raise ShaderError(f"{name}:1: the first line must be #version")
                self.out.append(line)
                for key, value in self.defines.items():
                    self.out.append(f"#define {key} {value}" if value else f"#define {key}")
                self.out.append(f"#line 2 {ident}")
                continue
            match = INCLUDE_LINE.match(line)
            if match:
                self._include(name, number, ident, match.group(1))
                continue
            if INCLUDE_LIKE.match(line) and not INCLUDE_SYSTEM.match(line):
                raise ShaderError(f'{name}:{number}: malformed #include (expected #include "path")')
            if not top and VERSION_LINE.match(line):
                raise ShaderError(f"{name}:{number}: #version in an included file")
            self.out.append(line)
        if top and not lines:
            raise ShaderError(f"{name}:1: the first line must be #version")
        self.stack.pop()
        self.done.append(name)

    def _include(self, parent: str, number: int, parent_id: int, path: str) -> None:
        if not _valid_include_path(path):
            raise ShaderError(f'{parent}:{number}: include path "{path}" must be relative to the shader root, '
                              "without '.' or '..' components")
        if path in self.stack:
            chain = "".join(f + " -> " for f in self.stack)
            raise ShaderError(f"{parent}:{number}: include cycle: {chain}{path}")
        if path in self.done:
            self.out.append("")
            return
        if len(self.stack) >= MAX_INCLUDE_DEPTH:
            raise ShaderError(f"{parent}:{number}: includes nested more than {MAX_INCLUDE_DEPTH} deep (from {self.stack[0]})")
        if not (self.root / path).is_file():
            raise ShaderError(f'{parent}:{number}: cannot open include "{path}"')
        ident = len(self.files)
        self.files.append(path)
        self.out.append(f"#line 1 {ident}")
        self._expand(path, ident, top=False)
        self.out.append(f"#line {number + 1} {parent_id}")


def expand_shader(root: Path | str, name: str, defines: Mapping[str, str] | None = None) -> ExpandedShader:
    """Expands `name` (relative to `root`) with the injected `defines`."""
    return _Expander(Path(root), defines or {}).run(name)


_MESA = re.compile(r"^(\d+):(\d+)\((\d+)\): ")
_NVIDIA = re.compile(r"^(\d+)\((\d+)\) : ")
_GLSLANG = re.compile(r"^(ERROR|WARNING): (\d+):(\d+): ")


def map_log_to_files(log: str, shader: ExpandedShader) -> str:
    """Rewrites "source:line" references of a compiler log into "file:line"."""
    def file(ident: str) -> str:
        i = int(ident)
        return shader.files[i] if i < len(shader.files) else f"source {ident}"

    out = []
    for line in log.split("\n"):
        if m := _MESA.search(line):
            line = f"{file(m[1])}:{m[2]}:{m[3]}: {line[m.end():]}"
        elif m := _NVIDIA.search(line):
            line = f"{file(m[1])}:{m[2]}: {line[m.end():]}"
        elif m := _GLSLANG.search(line):
            line = f"{m[1]}: {file(m[2])}:{m[3]}: {line[m.end():]}"
        out.append(line)
    return "\n".join(out)
