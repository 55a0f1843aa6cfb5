"""The importer over a public corpus of real-world test models: Assimp's (Debian's
assimp-testmodels, installed by scripts/bootstrap.sh), every file in a format the importer reads
(OBJ, PLY, STL, OFF, glTF, GLB; 100 files). Each must import to a mesh set that passes
`nusselt import --check`, or be refused with exit status 1 and a message that names the file and
its reason: never a crash, never a generic "could not read"."""
import subprocess
from pathlib import Path

import pytest

CORPUS = Path("/usr/share/assimp/models")
FORMATS = {".obj", ".ply", ".stl", ".off", ".gltf", ".glb"}
GENERIC = ("OpenMesh could not read it", "tinygltf gave no reason", "no triangle with a non-zero area\n")

# Refusals pinned to their reasons (the rest only have to name one).
EXPECTED_REFUSALS = {
    "glTF/BoxTextured-glTF/BoxTextured.gltf": "glTF 1.0",
    "glTF/BoxTextured-glTF-Binary/BoxTextured.glb": "a glTF 1.0 binary (GLB version 1)",
    "glTF/CesiumMilkTruck/CesiumMilkTruck.gltf": "glTF 1.0 (its 'accessors' is an object keyed by name",
    "glTF2/draco/2CylinderEngine.gltf": "Draco-compressed meshes (KHR_draco_mesh_compression)",
    "glTF2/RecursiveNodes/RecursiveNodes.gltf": "the node graph has a cycle",
    "glTF2/glTF-Asset-Generator/Mesh_PrimitiveMode/Mesh_PrimitiveMode_01.gltf": "its primitives are lines only",
    "glTF2/BoxWithInfinites-glTF-Binary/BoxWithInfinites.glb": "with non-finite vertex positions",
    "invalid/OutOfMemory.off": "more than the file can hold",
    "OBJ/box_UTF16BE.obj": "UTF-16 text",
    "OBJ/testline.obj": "no faces: 8 vertices in 6 lines",
    "PLY/points.ply": "no faces: 4 vertices",
}


def corpus_files():
    if not CORPUS.is_dir():
        return []
    return sorted(p for p in CORPUS.rglob("*") if p.is_file() and p.suffix.lower() in FORMATS)


def test_the_corpus_is_installed():
    files = corpus_files()
    assert len(files) >= 100, f"{CORPUS}: install Debian's assimp-testmodels (scripts/debian-packages.txt)"


@pytest.fixture(scope="module")
def outcomes(nusselt_bin, tmp_path_factory):
    folder = tmp_path_factory.mktemp("corpus")
    result = {}
    for k, f in enumerate(corpus_files()):
        out = folder / f"m{k}.numeta"
        done = subprocess.run([str(nusselt_bin), "import", str(f), "-o", str(out), "--levels", "1"],
                              capture_output=True, text=True, timeout=300)
        checked = None
        if done.returncode == 0:
            checked = subprocess.run([str(nusselt_bin), "import", "--check", str(out)], capture_output=True, text=True,
                                     timeout=300).returncode
        result[str(f.relative_to(CORPUS))] = (done.returncode, done.stdout + done.stderr, checked)
    return result


def test_every_model_imports_or_is_refused_for_a_named_reason(outcomes):
    assert len(outcomes) >= 100
    problems = []
    for name, (rc, text, checked) in outcomes.items():
        if rc == 0:
            if checked != 0:
                problems.append(f"{name}: imported, but the set fails --check")
        elif rc != 1:
            problems.append(f"{name}: exit status {rc} (a crash?)\n{text[-500:]}")
        elif str(CORPUS / name) not in text or any(g in text + "\n" for g in GENERIC):
            problems.append(f"{name}: refused without a named reason: {text.strip().splitlines()[-1]}")
    assert not problems, "\n".join(problems)
    imported = sum(rc == 0 for rc, _, _ in outcomes.values())
    assert imported >= 59, f"only {imported} of {len(outcomes)} import (59 did when this test was written)"


@pytest.mark.parametrize("name,reason", sorted(EXPECTED_REFUSALS.items()))
def test_known_refusals_name_their_reason(outcomes, name, reason):
    rc, text, _ = outcomes[name]
    assert rc == 1 and reason in text, text
