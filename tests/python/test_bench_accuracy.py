"""The accuracy-speed benchmark's quick mode (`bench_accuracy --quick`, under 2 minutes): it runs
end to end on a clean build, writes its report and plots, and its numbers are sane: finite, the
references' own noise well below the kernel's error, and the area-weighted kernel at R = 32
within a few per cent of the consistent reference on both scenes it measures."""
import re
import subprocess
import sys

import numpy as np
from PIL import Image

from nusselt_harness.paths import REPO_ROOT


def bench_accuracy(*args):
    done = subprocess.run([sys.executable, "-m", "nusselt_harness.bench_accuracy", *args], capture_output=True,
                          text=True, timeout=300, cwd=REPO_ROOT / "harness")
    assert done.returncode == 0, done.stderr


def test_quick_mode_writes_report_and_plots(nusselt_bin, tmp_path):
    bench_accuracy("--quick", "--bin", str(nusselt_bin), "--out", str(tmp_path), "--save", str(tmp_path / "m.json"))
    report = (tmp_path / "report.md").read_text()
    # The saved measurement reports again to the same text and plots, without measuring.
    (tmp_path / "again").mkdir()
    bench_accuracy("--report", str(tmp_path / "m.json"), "--out", str(tmp_path / "again"))
    assert (tmp_path / "again" / "report.md").read_text() == report
    assert "nan" not in report.lower() and "inf %" not in report
    for name in ("error_vs_time_cornell.png", "error_vs_time_half_occluded_disk.png", "cornell_point_error.png"):
        with Image.open(tmp_path / name) as image:
            assert image.size[0] > 300 and image.size[1] > 300
    # The references' median relative standard error, per scene.
    for scene, se in re.findall(r"^\| (cornell|half_occluded_disk) \| 0 \| 1024 \| \d+ \| [\d.]+ \| [\d.]+ \| ([\d.]+) % \|",
                                report, re.M):
        assert float(se) < 2.0, (scene, se)
    for scene in ("cornell", "half_occluded_disk"):
        section = report.split(f"`{scene}`, B = 0")[1].split("\n\n`")[0]
        row = [line for line in section.splitlines() if "kernel, area-weighted" in line and "| R = 32 |" in line][0]
        mean_error = float(row.split("|")[5].strip().rstrip(" %"))
        assert np.isfinite(mean_error) and mean_error < 8.0, row
