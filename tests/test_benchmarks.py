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


def test_checked_wrappers_share_compiled_templates():
    """fixedfunc.gl compiles one template per shape of checked wrapper (a
    first-frame cost: see README, Performance) and renames it per function:
    no wrapper keeps the template's name anywhere, and the wrapper the
    check names is the function itself."""
    import types
    from fixedfunc import gl

    def names(code):
        out = {code.co_name, code.co_qualname, code.co_filename, *code.co_names,
               *code.co_varnames, *code.co_cellvars, *code.co_freevars}
        for const in code.co_consts:
            if isinstance(const, types.CodeType):
                out |= names(const)
        return out
    wrappers = {n: f for n, f in vars(gl).items()
                if n.startswith("gl") and hasattr(f, "__wrapped__") and hasattr(f, "__code__")}
    assert len(wrappers) > 2 * len(gl._TEMPLATES) > 300
    for name, func in wrappers.items():
        code = func.__code__
        assert not any(gl._NAME in n for n in names(code)), name
        assert code.co_name == func.__wrapped__.__name__, name
        cells = dict(zip(code.co_freevars, func.__closure__ or ()))
        if code.co_name in cells:
            assert cells[code.co_name].cell_contents is func, name
