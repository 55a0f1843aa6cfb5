"""The files of the shader tree, and define combinations every stage file must accept."""
from nusselt_harness import SHADER_ROOT

STAGE_EXTENSIONS = {".comp": "comp", ".vert": "vert", ".frag": "frag", ".geom": "geom"}

# Every stage file compiles with no injected defines (each declares defaults); these extra
# combinations exercise define injection in the loader comparison and glslang validation.
DEFINE_COMBINATIONS = [
    {},
    {"NUSSELT_HARNESS": ""},
    {"SELFTEST_SCALE": "7u", "ZZ_LAST": "1", "AA_FIRST": "0"},
    {"NU_VIEW_RES": "8"},
    {"NU_VIEW_RES": "64"},
]


def all_files():
    return sorted(p.relative_to(SHADER_ROOT).as_posix() for p in SHADER_ROOT.rglob("*") if p.is_file())


def stage_files():
    return [f for f in all_files() if any(f.endswith(ext) for ext in STAGE_EXTENSIONS)]


def stage_of(name: str) -> str:
    return next(stage for ext, stage in STAGE_EXTENSIONS.items() if name.endswith(ext))
