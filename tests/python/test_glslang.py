"""Every file under shaders/ passes glslangValidator: each stage file as the loader expands it
(with each define combination), and every other file through a stage file that includes it."""
import shutil
import subprocess

import pytest

from nusselt_harness import SHADER_ROOT, expand_shader
from shader_tree import DEFINE_COMBINATIONS, all_files, stage_files, stage_of

GLSLANG = shutil.which("glslangValidator")


def validate(tmp_path, name, defines):
    expanded = expand_shader(SHADER_ROOT, name, defines)
    path = tmp_path / ("expanded." + stage_of(name))
    path.write_text(expanded.text)
    done = subprocess.run([GLSLANG, "-S", stage_of(name), str(path)], capture_output=True, text=True, timeout=60)
    return done.returncode, done.stdout + done.stderr, expanded


def test_glslang_is_installed():
    assert GLSLANG, "glslangValidator (Debian package glslang-tools) is required"


@pytest.mark.parametrize("name", stage_files())
@pytest.mark.parametrize("defines", DEFINE_COMBINATIONS, ids=lambda d: ",".join(d) or "none")
def test_stage_file_validates(tmp_path, name, defines):
    assert GLSLANG, "glslangValidator is required"
    code, log, _ = validate(tmp_path, name, defines)
    assert code == 0, log


def test_every_other_file_is_validated_through_an_include():
    included = set()
    for name in stage_files():
        included.update(expand_shader(SHADER_ROOT, name).files)
    never = [f for f in all_files() if f not in included]
    assert not never, f"files under shaders/ that no stage file includes (so glslang never checks them): {never}"


def test_glslang_rejects_a_broken_shader(tmp_path):
    """The validator step can fail: a broken expansion is caught, and its line maps back."""
    assert GLSLANG, "glslangValidator is required"
    from nusselt_harness import map_log_to_files
    from nusselt_harness.paths import REPO_ROOT
    broken = REPO_ROOT / "tests" / "data" / "broken_shaders"
    expanded = expand_shader(broken, "include_error.comp")
    path = tmp_path / "broken.comp"
    path.write_text(expanded.text)
    done = subprocess.run([GLSLANG, "-S", "comp", str(path)], capture_output=True, text=True, timeout=60)
    assert done.returncode != 0
    assert "bad_helper.glsl:4:" in map_log_to_files(done.stdout, expanded)


# Every variant of the hemisphere kernel a host can compile (gi/hemisphere_kernel.cpp and the
# harness): resolution x coverage x see-through x capture, the profiling stages, and the sharp
# emitters (area-weighted; the game's scheduler and its captured view, `irradiance --profile`) at
# every resolution with and without see-through and capture, and at every profiling stage; each
# with the tables read as buffer textures (NU_TEXEL_TABLES, the engine's) and as storage buffers
# (the harness's).
_KERNEL_VARIANTS = [{"NU_VIEW_RES": str(res), "NU_COVERAGE": coverage, "NU_TRANSMITTANCE": str(see), "NU_CAPTURE": str(cap)}
                   for res in (8, 16, 32, 64) for coverage in ("NU_COVERAGE_AREA", "NU_COVERAGE_POINT")
                   for see in (0, 1) for cap in (0, 1)] + \
                  [{"NU_COVERAGE": coverage, "NU_TRANSMITTANCE": str(see), "NU_PROFILE_STAGE": str(stage)}
                   for coverage in ("NU_COVERAGE_AREA", "NU_COVERAGE_POINT") for see in (0, 1) for stage in range(4)] + \
                  [{"NU_VIEW_RES": str(res), "NU_COVERAGE": "NU_COVERAGE_AREA", "NU_TRANSMITTANCE": str(see),
                    "NU_CAPTURE": str(cap), "NU_SHARP_EMITTERS": "1"}
                   for res in (8, 16, 32, 64) for see in (0, 1) for cap in (0, 1)] + \
                  [{"NU_COVERAGE": "NU_COVERAGE_AREA", "NU_TRANSMITTANCE": str(see), "NU_PROFILE_STAGE": str(stage),
                    "NU_SHARP_EMITTERS": "1"} for see in (0, 1) for stage in range(4)]
KERNEL_VARIANTS = [{**defines, "NU_TEXEL_TABLES": texels} for defines in _KERNEL_VARIANTS for texels in ("0", "1")]


@pytest.mark.parametrize("defines", KERNEL_VARIANTS, ids=lambda d: "-".join(d.values()))
def test_every_hemisphere_kernel_variant_validates(tmp_path, defines):
    assert GLSLANG, "glslangValidator is required"
    code, log, _ = validate(tmp_path, "gi/hemisphere_view.comp", defines)
    assert code == 0, log
