"""fixedfunc against Mesa's own fixed-function pipeline, side by side.

    python -m benchmarks [--cases a,b] [--rounds N] [--frames N] [--json PATH]
                         [--backend egl|osmesa] [--reference egl|osmesa] [--quick]

Every case runs its scene (benchmarks/scenes/, one source for both sides,
bound by star imports) through fixedfunc on a core profile and through
PyOpenGL on Mesa's compatibility profile, each side in its own process,
the sides alternating, for several rounds.  A round's figure is its median
frame time; the table shows the median over the rounds and the ratio
fixedfunc / Mesa: below 1 fixedfunc is faster.  Each process checks that
its final frame is not blank, and the two sides' final frames are compared
(exactly; a difference is reported, not hidden).
"""
import argparse
import json
import os
import platform
import shutil
import statistics
import subprocess
import sys
import tempfile
import time
from dataclasses import dataclass, field

from fixedfunc.progress import Progress

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))


@dataclass
class Case:
    name: str
    scene: str
    title: str
    size: int = 256
    frames: int = 20
    warmup: int = 2
    defs: dict = field(default_factory=dict)       # fixedfunc's scene globals
    mesa_defs: dict = None                           # Mesa's (default: defs)
    compare: bool = True                             # final frames must match
    rss: bool = False                                # report RSS growth
    latency: bool = False                            # process start to first frame
    max_rounds: int = None                           # (rss: one long round is enough)

    def job(self, side, frames, outdir):
        return {"case": self.name, "scene": self.scene, "size": self.size,
                "frames": frames, "warmup": self.warmup, "defs": self.defs,
                "mesa_defs": self.defs if self.mesa_defs is None else self.mesa_defs,
                "outdir": outdir}


CASES = {c.name: c for c in (
    Case("immediate", "immediate", "immediate mode, 20k verts/frame (glNormal3f + glVertex3f, "
         "GL_QUAD_STRIP, 1 light)"),
    Case("dlist_lights", "dlist_lights", "200k-triangle display list, 8 lights + specular",
         frames=10, warmup=1),
    Case("objects", "objects", "400 objects/frame (glPushMatrix, glTranslatef, glMaterialfv, "
         "glCallList of a cube, glPopMatrix)"),
    Case("rss", "objects", "RSS of the 400-object scene, growth after 100 warm-up frames",
         frames=2000, warmup=100, rss=True, max_rounds=1),
    Case("gouraud", "shading", "512x512 lit sphere list, GL_SMOOTH (Gouraud)", size=512,
         defs={"PHONG": False}),
    Case("phong", "shading", "512x512 lit sphere list, fixedfunc GL_PHONG_WIN vs Mesa's "
         "GL_SMOOTH", size=512, defs={"PHONG": True}, mesa_defs={"PHONG": False},
         compare=False),
    Case("texfog", "texfog", "textured, fogged scene (1600 quads, GL_LINEAR fog, GL_MODULATE)"),
    Case("first_frame", "objects", "process start to the first frame of the 400-object scene, "
         "shader caches cold and warm", frames=0, warmup=0, latency=True),
)}
# first_frame's configurations: Mesa's shader disk cache in a fresh folder
# (the first run cold, the second warm), or off.  Both sides' drivers use it.
# fixedfunc's program cache (programcache.py) off, or in a fresh folder of
# its own beside Mesa's (PROGRAM_CACHE); it needs Mesa's on (the binaries).
PROGRAM_CACHE = "(a fresh folder)"
LATENCY_CONFIGS = {"Mesa shader cache on": {"FIXEDFUNC_PROGRAM_CACHE": "0"},
                   "Mesa shader cache on, fixedfunc program cache on": {
                       "FIXEDFUNC_PROGRAM_CACHE": PROGRAM_CACHE},
                   "MESA_SHADER_CACHE_DISABLE=true": {"MESA_SHADER_CACHE_DISABLE": "true",
                                                      "FIXEDFUNC_PROGRAM_CACHE": "0"}}
QUICK_CONFIG = "Mesa shader cache on"  # (--quick's one)
SIDES = ("fixedfunc", "mesa")


def _child_env(workdir, extra=None):
    """The workers' environment: Python's bytecode cached (in the work
    folder, so that the checkout stays clean) as an installed package's is,
    even where PYTHONDONTWRITEBYTECODE is set, and so is the code fixedfunc
    generates at import (codecache.py)."""
    env = dict(os.environ)
    env.pop("PYTHONDONTWRITEBYTECODE", None)
    env["PYTHONPYCACHEPREFIX"] = os.path.join(workdir, "pycache")
    env["FIXEDFUNC_CODE_CACHE"] = os.path.join(workdir, "codecache")  # (fixedfunc.codecache)
    env.update(extra or {})
    return env


def _spawn(side, jobs, backend, workdir, env=None, tag=""):
    """Run one worker process; its parsed result."""
    spec_path = os.path.join(workdir, f"spec-{side}{tag}.json")
    result_path = os.path.join(workdir, f"result-{side}{tag}.json")
    spec = {"side": side, "backend": backend, "jobs": jobs, "result": result_path}
    spec["spawn_time"] = time.time()
    with open(spec_path, "w", encoding="utf-8") as f:
        json.dump(spec, f)
    proc = subprocess.run([sys.executable, "-m", "benchmarks.worker", spec_path], cwd=ROOT,
                          env=env or _child_env(workdir), capture_output=True, text=True)
    if proc.returncode != 0:
        raise RuntimeError(f"the {side} worker failed ({proc.returncode}):\n{proc.stderr}")
    with open(result_path, encoding="utf-8") as f:
        return json.load(f)


def _compare(path_a, path_b):
    import numpy as np
    a, b = np.load(path_a), np.load(path_b)
    if a.shape != b.shape:
        return f"shapes differ {a.shape} {b.shape}"
    diff = np.abs(a.astype(np.int16) - b.astype(np.int16)).max(axis=-1)
    n = int((diff > 0).sum())
    if not n:
        return "identical"
    return f"MISMATCH: {n} px differ (max {int(diff.max())}/255)"


def _machine():
    try:
        out = subprocess.run(["lscpu"], capture_output=True, text=True).stdout
        for line in out.splitlines():
            if line.startswith("Model name:"):
                model = line.split(":", 1)[1].strip()
                break
        else:
            model = platform.processor()
    except OSError:
        model = platform.processor()
    return f"{model}, {os.cpu_count()} CPUs"


def _latency(case, rounds, backends, workdir, progress, configs):
    """first_frame: per configuration and side, a cold run (fresh cache
    folders) and a warm one (the same folders again), each round."""
    out = {}
    for r in range(rounds):
        for name, extra in configs.items():
            for side in (SIDES if r % 2 == 0 else SIDES[::-1]):
                cache = tempfile.mkdtemp(prefix="cache-", dir=workdir)
                run_env = dict(extra, MESA_SHADER_CACHE_DIR=cache)
                if run_env.get("FIXEDFUNC_PROGRAM_CACHE") == PROGRAM_CACHE:
                    run_env["FIXEDFUNC_PROGRAM_CACHE"] = os.path.join(cache, "fixedfunc")
                env = _child_env(workdir, run_env)
                for temp in ("cold", "warm"):
                    progress.running(f"round {r + 1} first frame {side} {temp}")
                    outdir = os.path.join(workdir, f"latency-{r}-{side}-{temp}")
                    os.makedirs(outdir, exist_ok=True)
                    res = _spawn(side, [case.job(side, 0, outdir)], backends[side], workdir,
                                 env=env, tag=f"-lat{r}")["results"][0]
                    entry = out.setdefault(name, {}).setdefault(side, {}).setdefault(
                        temp, {"first_frame_s": [], "cpu_s": [], "context_s": [],
                               "disk_hits": [], "blank": False})
                    entry["first_frame_s"].append(res["spawn_to_first_frame_s"])
                    entry["cpu_s"].append(res["cpu_to_first_frame_s"])
                    entry["context_s"].append(res["spawn_to_context_s"])
                    entry["disk_hits"].append((res.get("stats") or {}).get("disk_hits"))
                    entry["blank"] |= res["blank"]
                    progress.step(f"round {r + 1} first frame {side} {temp}")
    for config in out.values():
        for side in config.values():
            for entry in side.values():
                entry["median_s"] = statistics.median(entry["first_frame_s"])
                entry["median_cpu_s"] = statistics.median(entry["cpu_s"])
    return out


def run(args):
    cases = [CASES[n] for n in args.cases]
    latency = [c for c in cases if c.latency]
    cases = [c for c in cases if not c.latency]
    rounds = 1 if args.quick and args.rounds is None else (args.rounds or 3)
    frames = {c.name: args.frames or (2 if args.quick else c.frames) for c in cases}
    if args.quick and args.frames is None:
        frames["rss"] = 20
    warmups = {c.name: (min(c.warmup, 2) if args.quick else c.warmup) for c in cases}
    backends = {"fixedfunc": args.backend, "mesa": args.reference}
    workdir = report_dir = tempfile.mkdtemp(prefix="fixedfunc-bench-")
    # --quick: one process per side for all cases (the smoke pass); else one
    # process per case and side, so that no case inherits another's state.
    groups = ([cases] if cases else []) if args.quick else [[c] for c in cases]
    rounds_of = [min(rounds, g[0].max_rounds or rounds) for g in groups]
    configs = ({QUICK_CONFIG: LATENCY_CONFIGS[QUICK_CONFIG]} if args.quick
               else LATENCY_CONFIGS)
    progress = Progress(2 * sum(rounds_of) + rounds * len(latency) * len(configs) * 4)
    # (one process first, so that the bytecode cache is warm for every run)
    subprocess.run([sys.executable, "-c", "import benchmarks.worker, fixedfunc.gl, OpenGL.GL"],
                   cwd=ROOT, env=_child_env(workdir), capture_output=True)
    raw = {c.name: {s: [] for s in SIDES} for c in cases}
    info = {}
    for r in range(rounds):
        for g, group in enumerate(groups):
            if r >= rounds_of[g]:
                continue
            order = SIDES if (r + g) % 2 == 0 else SIDES[::-1]
            for side in order:
                outdir = os.path.join(workdir, f"r{r}-{side}")
                os.makedirs(outdir, exist_ok=True)
                jobs = []
                for c in group:
                    job = c.job(side, frames[c.name], outdir)
                    job["warmup"] = warmups[c.name]
                    jobs.append(job)
                progress.running(f"round {r + 1} {side} {','.join(c.name for c in group)}")
                out = _spawn(side, jobs, backends[side], workdir, tag=f"-r{r}-g{g}")
                info[side] = out["info"]
                for res in out["results"]:
                    raw[res["case"]][side].append(res)
                progress.step(f"round {r + 1} {side} {','.join(c.name for c in group)}")
    report = {"machine": _machine(), "python": platform.python_version(), "info": info,
              "rounds": rounds, "cases": {}}
    for c in cases:
        entry = {"title": c.title, "size": c.size, "frames": frames[c.name]}
        for side in SIDES:
            runs = raw[c.name][side]
            per_round = [statistics.median(res["frame_s"]) * 1e3 for res in runs]
            cpu_round = [statistics.median(res["frame_cpu_s"]) * 1e3 for res in runs]
            entry[side] = {
                "ms_per_frame": statistics.median(per_round), "rounds_ms": per_round,
                "cpu_ms_per_frame": statistics.median(cpu_round), "rounds_cpu_ms": cpu_round,
                "setup_s": [res["setup_s"] for res in runs],
                "first_frame_s": [res["first_frame_s"] for res in runs],
                "blank": any(res["blank"] for res in runs),
                "rss_growth_pct": [100.0 * (res["rss_after"] - res["rss_before"])
                                   / res["rss_before"] for res in runs],
            }
            if side == "fixedfunc":
                entry[side]["stats"] = runs[-1].get("stats")
        entry["ratio"] = entry["fixedfunc"]["ms_per_frame"] / entry["mesa"]["ms_per_frame"]
        entry["cpu_ratio"] = (entry["fixedfunc"]["cpu_ms_per_frame"]
                              / entry["mesa"]["cpu_ms_per_frame"])
        if c.compare:
            entry["frame_check"] = _compare(raw[c.name]["fixedfunc"][0]["frame"],
                                            raw[c.name]["mesa"][0]["frame"])
        else:
            entry["frame_check"] = "not compared (Mesa has no Phong shading)"
        report["cases"][c.name] = entry
    if latency:
        report["first_frame"] = _latency(latency[0], rounds, backends, workdir, progress, configs)
    if "phong" in report["cases"] and "gouraud" in report["cases"]:
        ph, go = report["cases"]["phong"], report["cases"]["gouraud"]
        report["phong_over_gouraud"] = (ph["fixedfunc"]["ms_per_frame"]
                                        / go["fixedfunc"]["ms_per_frame"])
        report["phong_over_gouraud_cpu"] = (ph["fixedfunc"]["cpu_ms_per_frame"]
                                            / go["fixedfunc"]["cpu_ms_per_frame"])
    mismatched = any(e["frame_check"].startswith(("MISMATCH", "shapes")) or
                     e["fixedfunc"]["blank"] or e["mesa"]["blank"]
                     for e in report["cases"].values())
    if mismatched or args.keep:
        report["frames_dir"] = report_dir  # (kept: the frames compared, as .npy)
    else:
        shutil.rmtree(report_dir, ignore_errors=True)
    return report


def table(report):
    ff_info, mesa_info = report["info"].get("fixedfunc", {}), report["info"].get("mesa", {})
    lines = [f"machine: {report['machine']}; Python {report['python']}",
             f"fixedfunc: {ff_info.get('GL_RENDERER')} "
             f"({ff_info.get('GL_VERSION')}, {ff_info.get('backend')})",
             f"Mesa:      {mesa_info.get('GL_RENDERER')} "
             f"({mesa_info.get('GL_VERSION')}, {mesa_info.get('backend')})",
             f"median ms/frame (wall clock) over {report['rounds']} round(s); ratio = "
             "fixedfunc / Mesa (below 1: fixedfunc faster); CPU: the process's CPU time a "
             "frame (all threads: steadier on a shared machine)", "",
             "| case | fixedfunc ms | Mesa ms | ratio | fixedfunc CPU ms | Mesa CPU ms | "
             "CPU ratio | final frames |", "|---|---:|---:|---:|---:|---:|---:|---|"]
    for name, e in report["cases"].items():
        ff, me = e["fixedfunc"], e["mesa"]
        check = e["frame_check"]
        if ff["blank"] or me["blank"]:
            check = "BLANK FRAME " + check
        lines.append(f"| {name} | {ff['ms_per_frame']:.2f} | {me['ms_per_frame']:.2f} | "
                     f"{e['ratio']:.2f} | {ff['cpu_ms_per_frame']:.2f} | "
                     f"{me['cpu_ms_per_frame']:.2f} | {e['cpu_ratio']:.2f} | {check} |")
    for name, e in report["cases"].items():
        if name == "rss":
            ff = statistics.median(e["fixedfunc"]["rss_growth_pct"])
            me = statistics.median(e["mesa"]["rss_growth_pct"])
            lines.append(f"\nRSS growth over {e['frames']} frames after the warm-up: "
                         f"fixedfunc {ff:+.1f}%, Mesa {me:+.1f}%")
    if "phong_over_gouraud" in report:
        lines.append(f"fixedfunc Phong / fixedfunc Gouraud: {report['phong_over_gouraud']:.2f}"
                     f" (CPU: {report.get('phong_over_gouraud_cpu', float('nan')):.2f})")
    if "first_frame" in report:
        lines += ["", "first frame: ms from process start to the first frame drawn, wall "
                  "clock and the process's CPU time (all threads); 400-object scene; cold: "
                  "empty cache folders, warm: the second run", "",
                  "| shader caches | | fixedfunc cold | fixedfunc warm | Mesa cold | Mesa warm | "
                  "ratio cold | ratio warm |", "|---|---|---:|---:|---:|---:|---:|---:|"]
        for name, config in report["first_frame"].items():
            ff, me = config["fixedfunc"], config["mesa"]
            for label, k in (("wall", "median_s"), ("CPU", "median_cpu_s")):
                lines.append(
                    f"| {name} | {label} | {ff['cold'][k] * 1e3:.0f} | {ff['warm'][k] * 1e3:.0f}"
                    f" | {me['cold'][k] * 1e3:.0f} | {me['warm'][k] * 1e3:.0f} | "
                    f"{ff['cold'][k] / me['cold'][k]:.2f} | {ff['warm'][k] / me['warm'][k]:.2f} |")
    return "\n".join(lines)


def main(argv=None):
    parser = argparse.ArgumentParser(prog="python -m benchmarks", description=__doc__,
                                     formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--cases", default=",".join(CASES),
                        help=f"comma-separated, of: {', '.join(CASES)} (default: all)")
    parser.add_argument("--rounds", type=int, help="rounds of every case (default 3; --quick 1)")
    parser.add_argument("--frames", type=int, help="timed frames a case (default: the case's)")
    parser.add_argument("--backend", default="egl", choices=("egl", "osmesa"),
                        help="fixedfunc's backend")
    parser.add_argument("--reference", default="egl", choices=("egl", "osmesa"),
                        help="Mesa's: EGL pbuffer (surfaceless) or OSMesa")
    parser.add_argument("--quick", action="store_true",
                        help="the smoke pass: one short round, one process a side")
    parser.add_argument("--json", metavar="PATH", help="write the results as JSON")
    parser.add_argument("--keep", action="store_true",
                        help="keep the work folder (final frames as .npy; kept anyway "
                             "when frames differ)")
    args = parser.parse_args(argv)
    args.cases = [n.strip() for n in args.cases.split(",") if n.strip()]
    unknown = [n for n in args.cases if n not in CASES]
    if unknown:
        parser.error(f"unknown cases {unknown}; choose from {', '.join(CASES)}")
    report = run(args)
    print(table(report))
    if "frames_dir" in report:
        print(f"\nfinal frames (.npy) kept in {report['frames_dir']}")
    if args.json:
        with open(args.json, "w", encoding="utf-8") as f:
            json.dump(report, f, indent=1)
    bad = [n for n, e in report["cases"].items()
           if e["fixedfunc"]["blank"] or e["mesa"]["blank"]]
    bad += [n for n, config in report.get("first_frame", {}).items()
            if any(e["blank"] for side in config.values() for e in side.values())]
    return 1 if bad else 0


if __name__ == "__main__":
    sys.exit(main())
