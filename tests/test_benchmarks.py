"""The benchmarks' smoke pass (issue 13): ``python -m benchmarks --quick``
runs every case once, on both sides (one process a side; first_frame a
cold and a warm process a side), so that the benchmarks cannot rot: each
side's final frame must be drawn (not blank) and equal Mesa's wherever
Mesa can draw the same (Phong it cannot)."""
import json
import os
import subprocess
import sys

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
sys.path.insert(0, ROOT)


def test_quick_pass(tmp_path):
    out = tmp_path / "bench.json"
    env = dict(os.environ, PYTHONPATH=ROOT + os.pathsep + os.environ.get("PYTHONPATH", ""))
    proc = subprocess.run([sys.executable, "-m", "benchmarks", "--quick", "--frames", "1",
                           "--json", str(out)], cwd=ROOT, env=env, capture_output=True,
                          text=True, timeout=120)
    assert proc.returncode == 0, proc.stdout + proc.stderr
    report = json.loads(out.read_text())
    from benchmarks.__main__ import CASES
    assert set(report["cases"]) == {n for n, c in CASES.items() if not c.latency}
    for name, entry in report["cases"].items():
        for side in ("fixedfunc", "mesa"):
            assert not entry[side]["blank"], (name, side)
            assert entry[side]["ms_per_frame"] > 0, (name, side)
        if CASES[name].compare:
            assert entry["frame_check"] == "identical", (name, entry["frame_check"])
    assert "| immediate |" in proc.stdout and "ratio" in proc.stdout
    assert report["info"]["mesa"]["GL_RENDERER"] and report["info"]["fixedfunc"]["GL_RENDERER"]
    ff = report["cases"]["objects"]["fixedfunc"]["stats"]
    assert ff["compiles"] >= 1 and ff["draws"] > 0
    # first_frame: a cold and a warm process a side, their first frames drawn
    for side in report["first_frame"]["Mesa shader cache on"].values():
        for run in side.values():
            assert not run["blank"] and run["median_cpu_s"] > 0 and run["median_s"] > 0
    assert "| Mesa shader cache on | wall |" in proc.stdout
