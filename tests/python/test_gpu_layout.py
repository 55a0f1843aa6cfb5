"""nusselt_harness.layout reads every constant of shaders/gpu_layout.h, whatever its form, so that
Python holds no copy of one: hex and decimal integers, floats, expressions of other constants and
the list of view resolutions, each to the value C++ and GLSL give it."""

import re

import pytest

from nusselt_harness import layout
from nusselt_harness.layout import CONSTANTS, walk_entry
from nusselt_harness.paths import SHADER_ROOT


def test_every_define_of_the_header_is_read():
    header = (SHADER_ROOT / "gpu_layout.h").read_text()
    defined = set(re.findall(r"^#define (NU_\w+)", header, re.M))
    assert defined == set(CONSTANTS)


def test_each_form_of_constant_has_its_value():
    assert CONSTANTS["NU_NODE_LEVEL"] == 0xFFFF and CONSTANTS["NU_NO_REGION"] == 2**32 - 1  # hex
    assert CONSTANTS["NU_COVERAGE_AREA"] == 1 and CONSTANTS["NU_VIEW_THREADS"] == 64  # without and with u
    assert CONSTANTS["NU_OPTICAL_DEPTH_STEPS"] == 4096.0 and isinstance(CONSTANTS["NU_OPTICAL_DEPTH_STEPS"], float)
    assert CONSTANTS["NU_VIEW_ORIGIN_OFFSET"] == 1e-5
    assert CONSTANTS["NU_INV_PI"] == pytest.approx(1 / 3.141592653589793, rel=1e-15)
    assert CONSTANTS["NU_KERNEL_SLICE_VIEWS"] == CONSTANTS["NU_KERNEL_GROUPS"] * CONSTANTS["NU_MAX_VIEWS_PER_GROUP"]
    assert CONSTANTS["NU_PRIORITY_OVERDUE"] == CONSTANTS["NU_PRIORITY_BUCKETS"] - 1
    assert layout.VIEW_RESOLUTIONS == (8, 16, 32, 64)


def test_a_define_that_cannot_be_read_is_an_error_naming_it():
    with pytest.raises(ValueError, match="NU_BAD: cannot read 'sizeof"):
        layout._parse("#define NU_BAD sizeof(GpuPoint)\n")
    with pytest.raises(ValueError, match="NU_LATER is not defined above it"):
        layout._parse("#define NU_EARLY (NU_LATER + 1u)\n#define NU_LATER 2u\n")


def test_integer_division_as_in_c():
    assert layout._parse("#define NU_A 7u\n#define NU_B (NU_A / 2u)\n")[2]["NU_B"] == 3


def test_walk_entries_pack_count_above_level():
    assert walk_entry(5, 3, 2) == (5, 3 << 16 | 2)
    assert walk_entry(0, CONSTANTS["NU_WALK_MAX_COUNT"], CONSTANTS["NU_NODE_LEVEL"]) == (0, 0xFFFFFFFF)
    with pytest.raises(AssertionError):
        walk_entry(0, CONSTANTS["NU_WALK_MAX_COUNT"] + 1, 0)


def test_walk_ranges_cover_a_level_in_entries_of_at_most_the_largest_count():
    most = CONSTANTS["NU_WALK_MAX_COUNT"]
    entries = layout.walk_ranges(10, 2 * most + 3, 1)
    assert entries == [walk_entry(10, most, 1), walk_entry(10 + most, most, 1), walk_entry(10 + 2 * most, 3, 1)]
    assert layout.walk_ranges(0, 0, 0) == []
