"""Compile errors through moderngl name the real file and line, as in the engine."""
import pytest

from nusselt_harness import ShaderError, compile_compute
from nusselt_harness.paths import REPO_ROOT

BROKEN = REPO_ROOT / "tests" / "data" / "broken_shaders"


def test_error_in_the_top_file_names_it(gl):
    with pytest.raises(ShaderError) as error:
        compile_compute(gl, "syntax_error.comp", root=BROKEN)
    assert "syntax_error.comp:8:" in str(error.value)


def test_error_in_an_include_names_the_included_file(gl):
    with pytest.raises(ShaderError) as error:
        compile_compute(gl, "include_error.comp", root=BROKEN)
    assert "bad_helper.glsl:4:" in str(error.value)
    assert "undeclared_name" in str(error.value)


def test_a_fresh_context_is_4_3_core_or_later(fresh_gl):
    assert fresh_gl.version_code >= 430
    assert "GL_RENDERER" in fresh_gl.info
