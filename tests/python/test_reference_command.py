"""`nusselt reference`, the CPU Monte Carlo reference, from the command line: its table (the
columns of `nusselt irradiance` plus the standard error), its progress bar, clean failures, and
the GPU kernel measured against it on the analytic scenes."""
import subprocess

import numpy as np
import pytest

COLUMNS = "x y z nx ny nz Er Eg Eb Lr Lg Lb sEr sEg sEb"


def receiver(table):
    """Rows of the receiver's points under the emitter (normal +y, within the disk's radius)."""
    return (table[:, 4] > 0.999) & (np.hypot(table[:, 0], table[:, 2]) <= 1.0)


def test_table_columns_and_progress(nusselt_bin, tmp_path):
    done = subprocess.run([str(nusselt_bin), "reference", "coaxial_disk", "--spp", "1024", "--out", str(tmp_path / "r.csv")],
                          capture_output=True, text=True, timeout=120)
    assert done.returncode == 0, done.stderr
    assert "reference: 100 %" in done.stderr  # not a terminal: one progress line per 10 %
    assert COLUMNS in done.stdout and "1024 samples per point" in done.stdout
    lines = (tmp_path / "r.csv").read_text().splitlines()
    assert lines[0] == COLUMNS
    table = np.loadtxt(tmp_path / "r.csv", skiprows=1)
    assert table.shape[1] == 15 and np.isfinite(table).all()
    under = receiver(table)
    assert (table[under, 12:15] > 0).all()  # a standard error wherever light arrives


def test_same_seed_same_numbers_other_seed_other_numbers(run_nusselt, tmp_path):
    for name, seed in (("a", "3"), ("b", "3"), ("c", "4")):
        run_nusselt("reference", "half_occluded_disk", "--spp", "64", "--seed", seed, "--out", str(tmp_path / f"{name}.npy"))
    a, b, c = (np.load(tmp_path / f"{n}.npy") for n in "abc")
    assert a.tobytes() == b.tobytes()
    assert not np.array_equal(a[:, 6], c[:, 6])


@pytest.mark.parametrize("scene", ["coaxial_disk", "half_occluded_disk"])
def test_kernel_against_the_reference(run_nusselt, tmp_path, scene):
    """The GPU kernel at R = 32 (area-weighted) against the consistent reference: within 1 % plus
    3 standard errors at every receiver point under the emitter (the half-occluded disk's blocker
    edge is resolved by pixel centres, BENCHMARKS.md: a few per cent at some points)."""
    run_nusselt("irradiance", scene, "--res", "32", "--out", str(tmp_path / "k.npy"))
    run_nusselt("reference", scene, "--spp", "16384", "--out", str(tmp_path / "r.npy"))
    kernel, ref = np.load(tmp_path / "k.npy"), np.load(tmp_path / "r.npy")
    np.testing.assert_array_equal(kernel[:, :6], ref[:, :6])  # the same points, in the same order
    under = receiver(ref)
    e_kernel, e_ref, se = kernel[under, 6], ref[under, 6], ref[under, 12]
    relative = np.abs(e_kernel - e_ref) / e_ref
    if scene == "coaxial_disk":
        assert (np.abs(e_kernel - e_ref) <= 0.01 * e_ref + 3 * se).all()
    else:
        assert np.median(relative) < 0.01
        assert (np.abs(e_kernel - e_ref) <= 0.06 * e_ref + 3 * se).all()


def test_both_models_agree_without_bounces(run_nusselt, tmp_path):
    run_nusselt("reference", "half_occluded_disk", "--spp", "256", "--mode", "consistent", "--out", str(tmp_path / "c.npy"))
    run_nusselt("reference", "half_occluded_disk", "--spp", "256", "--mode", "physical", "--out", str(tmp_path / "p.npy"))
    np.testing.assert_allclose(np.load(tmp_path / "c.npy")[:, 6:9], np.load(tmp_path / "p.npy")[:, 6:9], atol=1e-6)


def test_the_physical_model_samples_the_lights_at_every_path_vertex(run_nusselt, tmp_path):
    """Next-event estimation with multiple importance sampling at every vertex: on the Cornell box
    with 3 bounces at 4,096 samples per point the median relative standard error is 0.7 % (it was
    8 % with light samples at the first vertex only; a NEE+MIS path tracer such as Mitsuba 3 is
    under 2 %). Unbiased: two seeds' estimates differ by their standard errors (z-scores of mean
    about 0 and spread about 1)."""
    tables = []
    for seed in (1, 2):
        out = tmp_path / f"r{seed}.npy"
        run_nusselt("reference", "cornell", "--mode", "physical", "--bounces", "3", "--spp", "4096", "--stride", "10",
                    "--seed", str(seed), "--out", str(out))
        tables.append(np.load(out).astype(np.float64)[::10])
    a, b = tables
    lit = (a[:, 6:9].mean(axis=1) > 0) & (b[:, 6:9].mean(axis=1) > 0)
    a, b = a[lit], b[lit]
    e, se = a[:, 6:9].mean(axis=1), a[:, 12:15].mean(axis=1)
    assert np.median(se / e) < 0.02
    z = (b[:, 6:9].mean(axis=1) - e) / np.hypot(se, b[:, 12:15].mean(axis=1))
    assert abs(z.mean()) < 4 / np.sqrt(len(z)) and 0.7 < z.std() < 1.4


def test_bad_arguments_fail_cleanly(nusselt_bin, tmp_path):
    for args, message in [(["reference", "nowhere.json", "--out", str(tmp_path / "x.npy")], "cannot open"),
                          (["reference", "furnace", "--out", str(tmp_path / "x.txt")], "must end in .npy or .csv"),
                          (["reference", "furnace", "--mode", "exact", "--out", str(tmp_path / "x.npy")], "exact"),
                          (["reference", "furnace", "--spp", "0", "--out", str(tmp_path / "x.npy")], "spp")]:
        done = subprocess.run([str(nusselt_bin), *args], capture_output=True, text=True, timeout=60)
        assert done.returncode != 0 and message in done.stderr + done.stdout, (args, done.stderr)
        assert not (tmp_path / "x.npy").exists() and not (tmp_path / "x.txt").exists()
