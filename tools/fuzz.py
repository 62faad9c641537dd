"""Differential fuzzing of fixedfunc against Mesa's fixed-function pipeline.

    python3 tools/fuzz.py --seed 0 --count 200 --backend both --checking both --shrink
    python3 tools/fuzz.py --minutes 10 --shrink --repro-dir fuzz-repros

Each seed makes a random legacy GL program (fixedfunc/fuzz.py), runs it on
Mesa (PyOpenGL, compatibility profile) and on fixedfunc in worker processes,
and compares per-call errors, query results, the final state and the pixels.
Each divergence is printed with its (shrunk) standalone repro; a summary of
divergence kinds closes the run.  The exit status is 1 when anything diverged
that is not a documented deviation.
"""
import argparse
import os
import sys
import time
from collections import Counter
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent.parent))

from fixedfunc import fuzz  # noqa: E402


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--seed", type=int, default=0, help="first seed (default 0)")
    ap.add_argument("--count", type=int, default=None, help="how many seeds (default 100)")
    ap.add_argument("--minutes", type=float, default=None, help="run seeds for this long instead")
    ap.add_argument("--backend", choices=("egl", "osmesa", "both"), default="egl")
    ap.add_argument("--checking", choices=("on", "off", "both"), default="on")
    ap.add_argument("--shrink", action="store_true", help="shrink each divergent program")
    ap.add_argument("--groups", type=int, default=None, help="groups per program (default 4-16)")
    ap.add_argument("--errors", type=float, default=0.08, help="weight of bad-call groups")
    ap.add_argument("--pixel-threshold", type=int, default=0,
                    help="a pixel differs when a channel differs by more than this (default 0)")
    ap.add_argument("--avoid", default="",
                    help="comma-separated generator features to leave out, to look past a known "
                         f"divergence: {', '.join(sorted(fuzz.FEATURES))}")
    ap.add_argument("--repro-dir", default=None, help="also write each repro script here")
    ap.add_argument("--quiet", action="store_true", help="print only the summary")
    ap.add_argument("--max-print", type=int, default=3,
                    help="print at most this many repros per divergence kind (default 3)")
    args = ap.parse_args(argv)

    backends = ("egl", "osmesa") if args.backend == "both" else (args.backend,)
    modes = ("on", "off") if args.checking == "both" else (args.checking,)
    avoid = frozenset(a for a in args.avoid.split(",") if a)
    unknown = avoid - set(fuzz.FEATURES)
    if unknown:
        ap.error(f"unknown --avoid features: {', '.join(sorted(unknown))}")
    count = args.count if args.count is not None else (None if args.minutes else 100)
    deadline = time.monotonic() + args.minutes * 60 if args.minutes else None
    repro_dir = Path(args.repro_dir) if args.repro_dir else None
    if repro_dir:
        repro_dir.mkdir(parents=True, exist_ok=True)

    kinds, printed, known = Counter(), Counter(), Counter()
    examples = {}
    seeds = 0
    start = time.monotonic()
    with fuzz.Fuzzer(backends, pixel_threshold=args.pixel_threshold) as fz:
        seed = args.seed
        while (count is None or seed < args.seed + count) and (deadline is None or time.monotonic() < deadline):
            for mode in modes:
                findings = fz.check(seed, mode, shrink=args.shrink, groups=args.groups,
                                    errors=args.errors, avoid=avoid,
                                    deadline=None if deadline is None else deadline + 120)
                for f in findings:
                    k = fuzz.kind_name(f.primary.kind)
                    label = f"{k} [known: {', '.join(f.known)}]" if f.known else k
                    (known if f.known else kinds)[label] += 1
                    examples.setdefault(label, f)
                    if not args.quiet and printed[label] < args.max_print:
                        printed[label] += 1
                        print("=" * 78)
                        print(fuzz.describe(f))
                        sys.stdout.flush()
                    if repro_dir:
                        name = f"seed{f.seed}-{f.backend}-{f.checking}.py"
                        (repro_dir / name).write_text(fuzz.repro(
                            f.shrunk or f.program, f.shrunk_divergences or f.divergences,
                            f.backend, f.checking, title=f"seed {f.seed}: {k}"))
            seed += 1
            seeds += 1
        restarts = {s: w.restarts for s, w in fz.workers.items() if w.restarts}
    took = time.monotonic() - start
    print("=" * 78)
    print(f"{seeds} seeds x {len(modes)} checking mode(s) x {len(backends)} backend(s) "
          f"in {took:.0f} s ({fz.runs} program runs)")
    if restarts:
        print(f"worker restarts: {restarts}")
    if not kinds and not known:
        print("no divergences")
    for title, counter in (("divergences", kinds), ("known deviations", known)):
        if counter:
            print(f"{title} (kind: count, first seed):")
            for label, n in counter.most_common():
                f = examples[label]
                print(f"  {n:4d}  {label}   (seed {f.seed}, {f.backend}, checking {f.checking})")
    return 1 if kinds else 0


if __name__ == "__main__":
    os.environ.setdefault("EGL_PLATFORM", "surfaceless")
    sys.exit(main())
