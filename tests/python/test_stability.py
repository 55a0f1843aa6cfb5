"""The fast subset of the numerical stability stress suite (harness/nusselt_harness/
bench_stability.py; the whole suite writes STABILITY.md): scene scale, offsets from the origin up
to where flattening refuses, sliver and degenerate triangles, coplanar overlaps, a T-junction, a
crease, near-tangent emitters, albedo towards 1, emission across its range and a view whose LOD
list overflows. Every row must be finite and within its stated tolerance of the closed form, or
refused with the expected message."""
import math

import pytest

from nusselt_harness import bench_stability as stability


@pytest.fixture(scope="module")
def rows(nusselt_bin):
    return stability.run_suite(nusselt_bin, fast=True)


def test_every_row_of_the_fast_stress_suite_passes(rows):
    failed = [f"{r.case} / {r.variant}: {r.outcome} (error {r.error}, tolerance {r.tolerance})" for r in rows if not r.ok]
    assert not failed, "\n".join(failed)
    assert {r.case for r in rows} == {"scene scale", "offset from the origin", "triangle aspect ratio",
                                      "degenerate triangles", "coplanar overlap", "T-junction", "crease and corner",
                                      "near-tangent emitter", "albedo towards 1", "emission", "LOD list overflow"}
    assert all(r.finite for r in rows if r.expected is not None)


def test_the_suite_can_fail(nusselt_bin, tmp_path):
    """A wrong closed form is reported as beyond tolerance, a refusal that does not happen as such."""
    runner = stability.Runner(nusselt_bin, tmp_path)
    row = runner.irradiance(stability.Row("check", "wrong closed form", stability.coaxial_disk_closed_form() * 1.01),
                            stability.coaxial_disk(), (0, 0, 0))
    assert not row.ok and row.outcome == "beyond tolerance" and row.error == pytest.approx(0.0099, abs=2e-4)
    row = runner.irradiance(stability.Row("check", "no refusal", None), stability.coaxial_disk(), (0, 0, 0),
                            refusal="move the scene nearer the origin")
    assert not row.ok and "expected a refusal" in row.outcome


def test_lamberts_formula_gives_the_disk_and_the_square():
    # A disk of radius r at height h on the axis: pi r^2 / (r^2 + h^2); the 4096-gon comes within 4e-7.
    assert stability.polygon_irradiance((0, 0, 0), (0, 1, 0), stability.regular_polygon((0, 1, 0), 1.0, 4096)) == \
        pytest.approx(math.pi / 2, rel=1e-6)
    # A unit square at height 1, centred: four 0.5 x 0.5 patches with the point under a corner, each
    # E = pi F = A / sqrt(1 + A^2) atan(A / sqrt(1 + A^2)) with A = 0.5 (the parallel-rectangle
    # form factor of two equal sides).
    a = 0.5
    patch = (a / math.sqrt(1 + a * a)) * math.atan(a / math.sqrt(1 + a * a))
    assert stability.polygon_irradiance((0, 0, 0), (0, 1, 0), stability.SQUARE) == pytest.approx(4 * patch, rel=1e-12)
