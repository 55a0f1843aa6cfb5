"""The kernel's tables read as buffer textures and its winner table as an image (NU_TEXEL_TABLES,
the engine's choice and the harness's default) give the bits of the same tables read as storage
buffers, in every variant the harness runs: the two read the same bytes, only the instructions
that fetch them differ (the engine's own check is Solver.TexelTablesGiveTheBitsOfStorageBuffers)."""
import numpy as np
import pytest

from nusselt_harness import HemisphereKernel
from nusselt_harness import buffer_texture as bt
from nusselt_harness.flat_scene import flatten_with_engine


@pytest.fixture(scope="module")
def valley(gl_session, nusselt_bin, tmp_path_factory):
    """Terrain levels, two-sided cards, clouds and the atmosphere (the see-through variant), the sun."""
    return flatten_with_engine(nusselt_bin, "valley", tmp_path_factory.mktemp("valley"))


@pytest.fixture(scope="module")
def cornell(gl_session, nusselt_bin, tmp_path_factory):
    return flatten_with_engine(nusselt_bin, "cornell", tmp_path_factory.mktemp("cornell"))


def lit(flat):
    """Every point sends out radiance between 1 and 2, so that every corner's radiance is read."""
    return np.repeat(1.0 + (np.arange(len(flat.points)) % 7)[:, None] / 7.0, 3, axis=1).astype(np.float32)


@pytest.mark.parametrize("scene, res, coverage, sharp", [
    ("valley", 16, "area", False), ("valley", 64, "area", False), ("valley", 32, "point", False),
    ("valley", 32, "area", True), ("cornell", 8, "area", False), ("cornell", 32, "area", True)])
def test_texel_tables_give_the_bits_of_storage_buffers(gl_session, request, scene, res, coverage, sharp):
    flat = request.getfixturevalue(scene)
    views = np.arange(0, len(flat.points), max(1, len(flat.points) // 60), dtype=np.uint32)
    texel_kernel = HemisphereKernel(gl_session, res, coverage, sharp_emitters=sharp)
    storage_kernel = HemisphereKernel(gl_session, res, coverage, sharp_emitters=sharp, texel_tables=False)
    for radiance in (flat.emission(), lit(flat)):  # (point-sampled, the valley's emission is a sub-pixel sun: 0)
        texels = texel_kernel.run_flat(flat, radiance, views)
        storage = storage_kernel.run_flat(flat, radiance, views)
        assert texels.irradiance.tobytes() == storage.irradiance.tobytes()
        assert texels.radiance.tobytes() == storage.radiance.tobytes()
        assert texels.stats.tobytes() == storage.stats.tobytes()
    # Nearly every view of the lit scene sees light (not the sun's, which face empty space).
    assert (texels.irradiance[views].max(axis=1) > 0).mean() > 0.9
    texel_kernel.release()
    storage_kernel.release()


def test_a_buffer_that_is_not_whole_texels_is_refused(gl_session):
    view = bt.BufferTexture()
    buffer = gl_session.buffer(reserve=20)
    try:
        with pytest.raises(ValueError, match="20 bytes is not a whole number of 16-byte texels"):
            view.bind(1, buffer, bt.GL_RGBA32UI)
        view.bind(8, buffer, bt.GL_R32F)  # five R32F texels: a level's
    finally:
        view.release()
        buffer.release()
