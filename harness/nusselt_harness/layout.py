"""The std430 structs and constants of shaders/gpu_layout.h, read from the header itself (no
hand-copied mirror to drift): every `struct Gpu...` becomes a numpy dtype (GpuPoint ->
GPU_POINT), every `#define NU_...` an entry of CONSTANTS (an int for integer literals, decimal or
hex, a float for floating ones, the value of an expression of other constants, a tuple for a
list such as NU_VIEW_RESOLUTIONS), and each dtype's size is checked against the header's own
static_assert. The driver's offsets are checked by `nusselt selftest` and the C++ tests."""
import re

import numpy as np

from .paths import SHADER_ROOT

_MEMBER_TYPES = {"vec3": ("<f4", 3), "vec4": ("<f4", 4), "uvec2": ("<u4", 2), "uvec4": ("<u4", 4),
                 "float": ("<f4", None), "uint": ("<u4", None)}


def _snake(name: str) -> str:
    return re.sub(r"(?<!^)(?=[A-Z])", "_", name).upper()


def _parse(header: str):
    text = re.sub(r"//[^\n]*", "", header)
    structs = {}
    for name, body in re.findall(r"struct (Gpu\w+) \{(.*?)\};", text, re.S):
        fields = []
        for declaration in filter(None, (d.strip() for d in body.split(";"))):
            kind, names = declaration.split(None, 1)
            code, count = _MEMBER_TYPES[kind]
            for member in (n.strip() for n in names.split(",")):
                fields.append((member, code, count) if count else (member, code))
        structs[name] = np.dtype(fields)
    sizes = dict((n, int(v)) for n, v in re.findall(r"static_assert\(sizeof\((Gpu\w+)\) == (\d+)", text))
    constants = {}
    for name, value in re.findall(r"^#define (NU_\w+)[ \t]+([^\n]+)$", text, re.M):
        constants[name] = _value(value.strip(), constants, name)
    return structs, sizes, constants


# One token of a define's value: hex, floating, decimal (C's suffix u allowed), a constant, an operator.
_TOKEN = re.compile(r"\s*(?:(0x[0-9a-fA-F]+)u?|(\d+\.\d*(?:e[-+]?\d+)?|\d+e[-+]?\d+)|(\d+)u?|(NU_\w+)"
                    r"|([-+*/()|,]|<<|>>))")


def _value(expression: str, known: dict, name: str):
    """A define's value: its literals (C's suffix u dropped) and earlier NU_ constants, evaluated
    as the C preprocessor and GLSL would (integer division for integers)."""
    python, at = [], 0
    while at < len(expression):
        match = _TOKEN.match(expression, at)
        if not match or match.end() == at:
            raise ValueError(f"gpu_layout.h: #define {name}: cannot read '{expression[at:]}'")
        hexadecimal, floating, decimal, constant, operator = match.groups()
        if constant is not None and constant not in known:
            raise ValueError(f"gpu_layout.h: #define {name}: {constant} is not defined above it")
        python.append(str(int(hexadecimal, 16)) if hexadecimal else floating or decimal or
                      (repr(known[constant]) if constant else ("//" if operator == "/" else operator)))
        at = match.end()
    return eval(" ".join(python), {"__builtins__": {}})  # only the literals and operators above


_STRUCTS, _SIZES, CONSTANTS = _parse((SHADER_ROOT / "gpu_layout.h").read_text())
for _name, _dtype in _STRUCTS.items():
    assert _SIZES.get(_name) == _dtype.itemsize, f"{_name}: {_dtype.itemsize} bytes here, the header says {_SIZES.get(_name)}"
STRUCTS = {_snake(name): dtype for name, dtype in _STRUCTS.items()}  # every struct, GpuPoint -> GPU_POINT

GPU_POINT, GPU_MATERIAL, GPU_TRIANGLE = _STRUCTS["GpuPoint"], _STRUCTS["GpuMaterial"], _STRUCTS["GpuTriangle"]
GPU_LOD_LEVEL, GPU_CHILD_RANGE, GPU_VIEW_STATS = _STRUCTS["GpuLodLevel"], _STRUCTS["GpuChildRange"], _STRUCTS["GpuViewStats"]
GPU_CLUSTER_NODE, GPU_CUT_ENTRY = _STRUCTS["GpuClusterNode"], _STRUCTS["GpuCutEntry"]
GPU_SUN, GPU_SUN_STATS = _STRUCTS["GpuSun"], _STRUCTS["GpuSunStats"]

VIEW_RESOLUTIONS = CONSTANTS["NU_VIEW_RESOLUTIONS"]


def walk_entry(first: int, count: int, level: int) -> tuple:
    """A walk entry (first, count << 16 | level), as nu_walk_entry in gpu_layout.h packs it."""
    assert 0 <= count <= CONSTANTS["NU_WALK_MAX_COUNT"] and 0 <= level <= CONSTANTS["NU_WALK_LEVEL_MASK"]
    return first, (count << CONSTANTS["NU_WALK_COUNT_SHIFT"]) | level


def walk_ranges(first: int, count: int, level: int) -> list:
    """Walk entries over `count` triangles of `level` from `first`, at most NU_WALK_MAX_COUNT each
    (how engine/scene/walk_roots.cpp splits a level into roots)."""
    most = CONSTANTS["NU_WALK_MAX_COUNT"]
    return [walk_entry(first + done, min(most, count - done), level) for done in range(0, count, most)]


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
