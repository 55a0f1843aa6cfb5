"""`nusselt scene flatten FOLDER` as the harness reads it: flat.json names its tables
(NAME.CRC.npy), so a flattening interrupted before flat.json's rename leaves the previous scene
loadable, and the tables of earlier flattenings are removed once the new one is in place."""
import re
import subprocess

import numpy as np

from nusselt_harness.flat_scene import load_flat_scene


def flatten(nusselt_bin, scene, folder):
    subprocess.run([str(nusselt_bin), "scene", "flatten", scene, str(folder)], check=True, capture_output=True,
                   timeout=120)


def test_an_interrupted_flattening_leaves_the_previous_scene_and_a_finished_one_cleans_up(nusselt_bin, tmp_path):
    flatten(nusselt_bin, "coaxial_disk", tmp_path)
    disk = load_flat_scene(tmp_path)
    names = sorted((p.name for p in tmp_path.iterdir()), key=lambda n: n != "flat.json")
    tables = (r"(children|levels|materials|nodes|nudges|points|shaded|shading_samples|suns|triangle_bounds|triangles)"
              r"\.[0-9a-f]{8}\.npy")
    assert names[0] == "flat.json" and len(names) == 12 and all(re.fullmatch(tables, n) for n in names[1:]), names
    # What a flattening of another scene leaves when it is killed before flat.json: new tables.
    other = tmp_path / "other"
    flatten(nusselt_bin, "cornell", other)
    for p in other.glob("*.npy"):
        p.rename(tmp_path / p.name)
    (tmp_path / "points.npy").write_bytes(b"an older writer's table")
    again = load_flat_scene(tmp_path)
    assert np.array_equal(again.points, disk.points) and np.array_equal(again.triangles, disk.triangles)
    # A finished flattening replaces it and removes every table flat.json does not name.
    flatten(nusselt_bin, "cornell", tmp_path)
    cornell = load_flat_scene(tmp_path)
    assert len(cornell.points) == 1720
    assert len(list(tmp_path.glob("*.npy"))) == 11 and not (tmp_path / "points.npy").exists()
