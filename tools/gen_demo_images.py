"""Regenerate docs/images/<demo>.png for every demo (the README shows them).

    python3 tools/gen_demo_images.py [--out docs/images] [NAME ...]

Each is ``fixedfunc demo NAME --headless --out docs/images/NAME.png`` at the
size below, rendered by fixedfunc itself.  A demo that fails is reported
(one line) and the others still run; the exit status is then 1.
"""
import argparse
import os
import subprocess
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT))

from fixedfunc.demo import DEMOS  # noqa: E402

# The README's picture sizes (each demo's own aspect ratio, about 320 wide).
SIZES = {"lighting": "480x360", "material": "320x240", "teapots": "250x300",
         "shading": "480x176", "glsl_phong": "320x240", "spot": "320x240"}


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--out", default=str(ROOT / "docs" / "images"))
    parser.add_argument("names", nargs="*", metavar="NAME", help="default: every demo")
    args = parser.parse_args(argv)
    unknown = [n for n in args.names if n not in DEMOS]
    if unknown:
        parser.error(f"unknown demo {unknown[0]!r} (choose from {', '.join(DEMOS)})")
    os.makedirs(args.out, exist_ok=True)
    env = dict(os.environ, DISPLAY="")
    env.pop("WAYLAND_DISPLAY", None)
    failed = 0
    for name in args.names or DEMOS:
        path = Path(args.out) / f"{name}.png"
        r = subprocess.run([sys.executable, "-m", "fixedfunc", "demo", name, "--headless",
                            "--size", SIZES.get(name, "320x320"), "--out", str(path)],
                           capture_output=True, text=True, env=env, cwd=ROOT)
        if r.returncode != 0:
            failed += 1
            last = (r.stderr.strip().splitlines() or ["(no message)"])[-1]
            print(f"{name}: failed: {last}", file=sys.stderr)
        else:
            print(f"wrote {os.path.relpath(path, ROOT)}")
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main())
