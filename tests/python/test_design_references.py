"""Every design reference in the code and the docs names a file in the repository (docs/README.md
is the index), so that someone who clones it can follow each one."""

import re
import subprocess
from pathlib import Path

ROOT = Path(__file__).resolve().parents[2]
TEXT = ("*.cpp", "*.h", "*.c", "*.glsl", "*.comp", "*.vert", "*.frag", "*.py", "*.md", "*.txt", "*.sh")
# A path to a Markdown file in a folder: docs/lod.md, engine/scene/mesh-format.md (a bare name
# such as report.md is a file a benchmark writes, not a citation), and the top-level documents.
MARKDOWN_PATH = re.compile(r"(?<![\w./-])((?:[\w-]+/)+[\w-]+\.md|README\.md|BENCHMARKS\.md|STABILITY\.md)\b")
MARKDOWN_LINK = re.compile(r"\]\(([^)#\s]+\.md)(?:#[^)]*)?\)")
# Documents that live outside the repository, which the code once cited.
OUTSIDE = re.compile(r"DESIGN-NOTES|MISSION(?![_S])")


SELF = "tests/python/test_design_references.py"  # its made-up references are what the checks must find


def tracked():
    listed = subprocess.run(["git", "ls-files", *TEXT], cwd=ROOT, check=True, capture_output=True, text=True)
    return [p for p in listed.stdout.split() if "/glad/" not in p and p != SELF]


def unresolved(path, text):
    wrong = []
    here = (ROOT / path).parent
    for target in MARKDOWN_LINK.findall(text):
        if not (here / target).is_file():
            wrong.append(f"{path}: link to {target}")
    for target in MARKDOWN_PATH.findall(text):
        if not (ROOT / target).is_file() and not (here / target).is_file():
            wrong.append(f"{path}: {target}")
    return wrong


def test_every_cited_document_is_in_the_repository():
    wrong = []
    for path in tracked():
        wrong += unresolved(path, (ROOT / path).read_text(errors="replace"))
    assert wrong == []


def test_nothing_cites_a_document_outside_the_repository():
    cited = [f"{path}:{n}" for path in tracked()
             for n, line in enumerate((ROOT / path).read_text(errors="replace").splitlines(), 1)
             if OUTSIDE.search(line)]
    assert cited == []


def test_the_design_index_lists_every_page():
    index = (ROOT / "docs" / "README.md").read_text()
    pages = {p.name for p in (ROOT / "docs").glob("*.md")} - {"README.md"}
    assert pages and pages <= set(MARKDOWN_LINK.findall(index))


def test_the_check_finds_a_dangling_reference():
    assert unresolved("gi/x.h", "// see docs/no-such-page.md and [a](missing.md)") == [
        "gi/x.h: link to missing.md", "gi/x.h: docs/no-such-page.md"]
    assert unresolved("gi/x.h", "// see docs/lod.md, BENCHMARKS.md") == []
