"""The house's layers, read from the code's own includes (docs/layers.md).

Every C++ file names the files it includes by their path from the repository root (the one include
root of every target), so an include is an edge between two files and the folder of a file says
its layer. These tests fail when an include runs from a lower layer to a higher one or sideways
between layers that must not know each other, when the file graph has a cycle, and when an include
does not name a file from the root.
"""

import re
import subprocess
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[2]

# Each layer and the layers it may include, from the bottom of the house to the top. A layer is a
# folder; a file belongs to the longest one its path starts with.
LAYERS = {
    "shaders": set(),  # gpu_layout.h: the facts C++, GLSL and Python share
    "engine/io": set(),
    "engine/lod": {"engine/io", "shaders"},
    "engine/scene": {"engine/lod", "engine/io", "shaders"},
    "engine/gl": {"engine/io", "shaders"},
    "engine/raycast": {"engine/scene", "engine/lod", "engine/io", "shaders"},
    "engine/render": {"engine/gl", "engine/scene", "engine/lod", "engine/io", "shaders"},
    "gi": {"engine/gl", "engine/scene", "engine/lod", "engine/io", "shaders"},
    "content": {"engine/scene", "engine/lod", "engine/io", "shaders"},
    "reference": {"engine/raycast", "engine/scene", "engine/lod", "engine/io", "shaders"},
}
BELOW_APPS = set(LAYERS)
LAYERS["apps/game"] = BELOW_APPS
LAYERS["apps/viewer"] = BELOW_APPS
LAYERS["apps/cli"] = BELOW_APPS | {"apps/game", "apps/viewer"}
TESTS = ("tests/cpp", "tests/fuzz")  # may include any layer

INCLUDE = re.compile(r'^\s*#\s*include\s+([<"])([^>"]+)[>"]', re.M)


def sources():
    listed = subprocess.run(["git", "ls-files", "*.cpp", "*.h", "*.c"], cwd=ROOT, check=True,
                            capture_output=True, text=True).stdout.split()
    return [p for p in listed if "/glad/" not in p]


def layer_of(path):
    matches = [layer for layer in list(LAYERS) + list(TESTS) if path == layer or path.startswith(layer + "/")]
    return max(matches, key=len) if matches else None


@pytest.fixture(scope="module")
def graph():
    edges = {}
    for path in sources():
        text = (ROOT / path).read_text()
        edges[path] = [(kind, target) for kind, target in INCLUDE.findall(text)]
    return edges


def test_every_source_file_is_in_a_layer(graph):
    assert [p for p in graph if layer_of(p) is None] == []


def test_every_include_names_a_file_from_the_repository_root(graph):
    own = tuple(folder + "/" for folder in ("engine", "gi", "content", "reference", "apps", "shaders", "tests"))
    wrong = []
    for path, includes in graph.items():
        for kind, target in includes:
            if kind == '"' and not (ROOT / target).is_file():
                wrong.append(f"{path}: \"{target}\" is not a path from the root")
            if kind == "<" and target.startswith(own):
                wrong.append(f"{path}: <{target}> is the project's own file: write it in quotes")
    assert wrong == []


def wrong_way_includes(graph):
    wrong = []
    for path, includes in graph.items():
        source = layer_of(path)
        if source in TESTS:
            continue
        for kind, target in includes:
            if kind != '"':
                continue
            into = layer_of(target)
            if into != source and into not in LAYERS[source]:
                wrong.append(f"{path} ({source}) includes {target} ({into})")
    return wrong


def include_cycles(graph):
    state = {}  # path -> "open" while on the stack, "done" after
    cycles = []

    def visit(path, stack):
        state[path] = "open"
        for kind, target in graph.get(path, []):
            if kind != '"' or target not in graph:
                continue
            if state.get(target) == "open":
                cycles.append(stack[stack.index(target):] + [target])
            elif target not in state:
                visit(target, stack + [target])
        state[path] = "done"

    for path in sorted(graph):
        if path not in state:
            visit(path, [path])
    return cycles


def test_no_include_runs_up_or_sideways(graph):
    assert wrong_way_includes(graph) == []


def test_the_include_graph_has_no_cycle(graph):
    assert include_cycles(graph) == []


def test_the_checks_see_a_wrong_include_and_a_cycle():
    """The checks find what they are for, on a made-up graph: the foundation including an
    application, two sibling layers knowing each other, and a cycle of three files."""
    made_up = {
        "engine/io/byte_cursor.h": [('"', "engine/scene/scene_error.h")],
        "engine/scene/scene_error.h": [],
        "engine/render/display_pass.h": [('"', "gi/update_scheduler.h")],
        "gi/update_scheduler.h": [('"', "apps/game/player.h")],
        "apps/game/player.h": [('"', "engine/render/display_pass.h")],
    }
    assert len(wrong_way_includes(made_up)) == 3
    assert include_cycles(made_up) == [["apps/game/player.h", "engine/render/display_pass.h",
                                        "gi/update_scheduler.h", "apps/game/player.h"]]
