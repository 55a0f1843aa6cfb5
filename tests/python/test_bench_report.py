"""The benchmarks' report writing apart from their measurement (bench_report.py): the Markdown
table, the saved measurement's round trip (atomic: a measurement JSON cannot hold leaves no
file), and every bench_*.py split into a `measure` that prints nothing and a report that runs
nothing."""
import ast

import numpy as np
import pytest

from nusselt_harness import bench_report
from nusselt_harness.paths import REPO_ROOT

HARNESS = REPO_ROOT / "harness" / "nusselt_harness"
BENCHES = sorted(p for p in HARNESS.glob("bench_*.py") if p.name != "bench_report.py")


def test_table_is_markdown():
    assert bench_report.table(["a", "b"], [[1, "x"], [2.5, "y"]]) == "| a | b |\n|---|---|\n| 1 | x |\n| 2.5 | y |"
    assert bench_report.table(["only"], []) == "| only |\n|---|"


def test_a_saved_measurement_reads_back(tmp_path):
    measured = {"rows": [{"res": np.int64(32), "views_per_s": np.float32(0.5), "lit": np.bool_(True)}],
                "positions": np.arange(6.0).reshape(2, 3), "latency": (3, 1.5), "none": None}
    bench_report.save(measured, tmp_path / "m.json")
    back = bench_report.load(tmp_path / "m.json")
    assert back == {"rows": [{"res": 32, "views_per_s": 0.5, "lit": True}],
                    "positions": [[0.0, 1.0, 2.0], [3.0, 4.0, 5.0]], "latency": [3, 1.5], "none": None}


def test_a_measurement_json_cannot_hold_leaves_no_file(tmp_path):
    with pytest.raises(TypeError, match="set"):
        bench_report.save({"rows": {1, 2}}, tmp_path / "m.json")
    assert list(tmp_path.iterdir()) == []


def test_report_of_a_file_that_is_not_a_measurement_says_so(tmp_path):
    (tmp_path / "bad.json").write_text("{ not json")
    with pytest.raises(SystemExit, match="bad.json: not a saved measurement"):
        bench_report.load(tmp_path / "bad.json")


def calls(function: ast.FunctionDef) -> set[str]:
    names = set()
    for node in ast.walk(function):
        if isinstance(node, ast.Call):
            f = node.func
            names.add(f.id if isinstance(f, ast.Name) else f.attr if isinstance(f, ast.Attribute) else "")
    return names


@pytest.mark.parametrize("path", BENCHES, ids=lambda p: p.stem)
def test_every_benchmark_measures_apart_from_its_report(path):
    functions = {f.name: f for f in ast.parse(path.read_text()).body if isinstance(f, ast.FunctionDef)}
    assert "measure" in functions, f"{path.name} has no measure(args)"
    assert "print" not in calls(functions["measure"]), f"{path.name}: measure() prints: the report's job"
    main = calls(functions["main"])
    assert main & {"run", "measurement"}, f"{path.name}: main() does not go through bench_report"
    if "report" in functions:
        report = calls(functions["report"])
        assert not report & {"run", "create_context", "measure", "subprocess", "print"}, \
            f"{path.name}: report() measures or prints: {report}"
    else:
        assert "write" in main, f"{path.name} has no report(measured)"


def test_the_check_above_catches_a_benchmark_that_prints_while_measuring(tmp_path):
    fake = tmp_path / "bench_fake.py"
    fake.write_text("def measure(args):\n    print('| 1 |')\n    return {}\n\ndef main():\n    run()\n")
    with pytest.raises(AssertionError, match="measure\\(\\) prints"):
        test_every_benchmark_measures_apart_from_its_report(fake)
