"""shaders/selftest/reduce.comp run through moderngl against a numpy emulation, at the sizes
and scales of the C++ self-test and in a seeded randomized ("chaos") sweep; and the layout
probe compiles in the harness too."""
import numpy as np
import pytest

from nusselt_harness import compile_compute, read_array, storage_buffer
from nusselt_harness.layout import CONSTANTS

GROUP = CONSTANTS["NU_SELFTEST_GROUP_SIZE"]


def emulate(values: np.ndarray, scale: int) -> np.ndarray:
    padded = np.zeros(-(-len(values) // GROUP) * GROUP, dtype=np.uint32)
    padded[: len(values)] = values
    with np.errstate(over="ignore"):
        return (padded.reshape(-1, GROUP).astype(np.uint64) * scale).sum(axis=1).astype(np.uint32)


def run_reduce(ctx, values: np.ndarray, scale: int) -> np.ndarray:
    shader = compile_compute(ctx, "selftest/reduce.comp", {"SELFTEST_SCALE": f"{scale}u"})
    groups = -(-len(values) // GROUP)
    source = storage_buffer(ctx, values.astype(np.uint32), binding=0)
    sums = storage_buffer(ctx, nbytes=4 * groups, binding=1)
    shader.run(groups)
    out = read_array(sums, np.uint32)
    source.release(); sums.release(); shader.release()
    return out


@pytest.mark.parametrize("count", [1, GROUP - 1, GROUP, GROUP + 1, 100003])
def test_reduce_matches_numpy(gl, rng, count):
    values = rng.integers(0, 2**16, size=count, dtype=np.uint32)
    np.testing.assert_array_equal(run_reduce(gl, values, 3), emulate(values, 3))


def test_reduce_wraps_like_uint32(gl):
    values = np.full(GROUP, 2**31 + 5, dtype=np.uint32)
    np.testing.assert_array_equal(run_reduce(gl, values, 2), emulate(values, 2))


def test_reduce_chaos(gl, rng):
    for _ in range(12):
        count = int(rng.integers(1, 5000))
        scale = int(rng.integers(0, 1000))
        values = rng.integers(0, 2**32, size=count, dtype=np.uint64).astype(np.uint32)
        np.testing.assert_array_equal(run_reduce(gl, values, scale), emulate(values, scale))


def test_layout_probe_compiles(gl):
    compile_compute(gl, "selftest/layout_probe.comp").release()
