"""The hemicube projection variant (harness hemicube.py) the accuracy benchmark compares: its
weights integrate the cosine-weighted hemisphere exactly, a closed emitter gives pi L to pixel
rounding, and the coaxial disk comes out within its pixel-resolution error."""
import numpy as np
import pytest

from nusselt_harness.flat_scene import flatten_with_engine
from nusselt_harness.hemicube import Hemicube, face_weights


@pytest.mark.parametrize("res", [8, 32])
def test_weights_sum_to_one_and_approach_the_cosine_integral(res):
    w = face_weights(res)
    assert w.sum() == pytest.approx(1.0, abs=1e-12)
    assert (w[1:, : res // 2] == 0).all()  # the sides' lower halves are below the horizon
    # The top face's share tends to its exact form factor: four 1 x 1 rectangles at distance 1,
    # each (1 / 2 pi) * 2 * atan(1 / sqrt 2) / sqrt 2, together 0.5541.
    top_exact = 4 / (2 * np.pi) * 2 * np.arctan(1 / np.sqrt(2)) / np.sqrt(2)
    assert abs(w[0].sum() - top_exact) < (0.05 if res == 8 else 0.005)


@pytest.mark.parametrize("scene, expected, tolerance", [("furnace", np.pi, 1e-5), ("coaxial_disk", np.pi / 2, 0.03)])
def test_closed_forms(gl_session, nusselt_bin, tmp_path, scene, expected, tolerance):
    flat = flatten_with_engine(nusselt_bin, scene, tmp_path / "flat")
    if scene == "furnace":
        radiance = np.ones((len(flat.points), 3))  # a closed surface of radiance 1
        views = np.arange(0, len(flat.points), 17)
    else:
        radiance = flat.emission()
        views = np.nonzero((np.abs(flat.points["position"]).sum(axis=1) < 1e-6) & (flat.points["normal"][:, 1] > 0.5))[0]
    cube = Hemicube(gl_session, 32)
    e = cube.run_flat(flat, radiance, views)[:, 0]
    cube.release()
    np.testing.assert_allclose(e, expected, rtol=tolerance)
