"""examples/python/gap_study.py runs and writes its table and PNG."""

import os
import subprocess
import sys

import pandas as pd


def test_gap_study_writes_the_table_and_the_png(source_dir, tmp_path):
    script = os.path.join(source_dir, "examples", "python", "gap_study.py")
    out = tmp_path / "study"
    done = subprocess.run([sys.executable, script, "--out", str(out)], capture_output=True, text=True,
                          timeout=900)
    assert done.returncode == 0, done.stderr
    assert "20 instances" in done.stdout
    for method in ["sga", "cbba", "cnp", "exact"]:
        assert any(line.startswith(method) for line in done.stdout.splitlines()), done.stdout
    png = out / "gaps.png"
    assert png.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    gaps = pd.read_csv(out / "gaps.csv")
    assert len(gaps) == 80 and set(gaps.method) == {"sga", "cbba", "cnp", "exact"}
    # The optimum is proved and no heuristic beats it.
    assert gaps.optimum.notna().all()
    assert (gaps.gap >= -1e-6).all()
    assert (gaps[gaps.method == "exact"].gap.abs() <= 1e-6).all()
