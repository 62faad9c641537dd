"""The ``fixedfunc`` command: ``info``, ``render``, ``run``, ``check`` and ``demo``."""
import argparse
import sys


def _info(args):
    import fixedfunc
    from fixedfunc import backends
    print(f"fixedfunc {fixedfunc.__version__}")
    working = []
    for name in backends.BACKENDS:
        try:
            if name in backends.HEADLESS:
                ctx = fixedfunc.headless(4, 4, backend=name)
            else:  # glfw: a hidden window
                ctx = fixedfunc.window(4, 4, visible=False, backend=name)
        except fixedfunc.BackendUnavailable as exc:
            print(f"backend {name}: unavailable: {exc}")
            continue
        info = ctx.info
        ctx.release()
        working.append(name)
        print(f"backend {name}: available")
        print(f"  GL_RENDERER: {info['GL_RENDERER']}")
        print(f"  GL_VERSION:  {info['GL_VERSION']}")
    print("backends available: " + (", ".join(working) if working else "none"))
    return 0 if working else 1


def _render(args):
    import fixedfunc
    from fixedfunc import gl, glu
    from fixedfunc.scenes import SCENES
    try:
        w, h = (int(v) for v in args.size.lower().split("x"))
    except ValueError:
        print(f"--size wants WIDTHxHEIGHT, not {args.size!r}", file=sys.stderr)
        return 2
    ctx = fixedfunc.headless(w, h, backend=args.backend, samples=args.samples)
    with ctx:
        SCENES[args.scene](gl, glu, w, h)
        ctx.save(args.out)
    print(f"wrote {args.out} ({w}x{h}, {ctx.backend}, scene {args.scene!r})")
    ctx.release()
    return 0


def _size(text):
    try:
        w, h = (int(v) for v in text.lower().split("x"))
    except ValueError:
        raise argparse.ArgumentTypeError(f"--size wants WIDTHxHEIGHT, not {text!r}") from None
    if w <= 0 or h <= 0:
        raise argparse.ArgumentTypeError(f"--size wants a positive WIDTHxHEIGHT, not {text!r}")
    return w, h


def _positive(text):
    try:
        n = int(text)
    except ValueError:
        n = 0
    if n < 1:
        raise argparse.ArgumentTypeError(f"--frames wants a whole number of 1 or more, not {text!r}")
    return n


def _run(args):
    from fixedfunc.run import run_script
    mode = "headless" if args.headless else "window" if args.window else "auto"
    return run_script(args.script, args.args, mode=mode, frames=args.frames, out=args.out,
                      size=args.size, backend=args.backend, seed=args.seed)


def _demo(args):
    from fixedfunc import demo
    if args.list:
        demo.list_demos()
        return 0
    if args.name not in demo.DEMOS:
        print(f"fixedfunc demo: unknown demo {args.name!r} (choose from "
              f"{', '.join(demo.DEMOS)}; `fixedfunc demo --list` describes them)",
              file=sys.stderr)
        return 2
    if args.keys is not None and args.name != "lighting":
        print("fixedfunc demo: --keys is for the lighting demo", file=sys.stderr)
        return 2
    from fixedfunc.run import run_script
    mode = "headless" if args.headless else "window" if args.window else "auto"
    program_args = [] if args.keys is None else ["--keys", args.keys]
    return run_script(str(demo.demo_path(args.name)), program_args, mode=mode,
                      frames=args.frames, out=args.out, size=args.size, backend=args.backend)


def _check(args):
    from fixedfunc.check import main as check_main
    return check_main(args.scripts)


class _Parser(argparse.ArgumentParser):
    """Usage errors in one line, naming where the help is."""

    def error(self, message):
        print(f"{self.prog}: {message} (see `{self.prog} --help`)", file=sys.stderr)
        sys.exit(2)


def main(argv=None):
    from fixedfunc.scenes import DEFAULT, SCENES
    parser = _Parser(prog="fixedfunc", description=__doc__)
    sub = parser.add_subparsers(dest="command", required=True, parser_class=_Parser)
    p = sub.add_parser("info", help="backends, GL renderer and version, fixedfunc version")
    p.set_defaults(func=_info)
    p = sub.add_parser("render", help="render a demo scene headless to a PNG")
    p.add_argument("out", nargs="?", default="fixedfunc-demo.png")
    p.add_argument("--scene", choices=sorted(SCENES), default=DEFAULT)
    p.add_argument("--size", default="640x480")
    p.add_argument("--backend", choices=["auto", "egl", "osmesa"], default="auto")
    p.add_argument("--samples", type=int, default=0)
    p.set_defaults(func=_render)
    p = sub.add_parser(
        "run", help="run a PyOpenGL + GLUT program unchanged on fixedfunc",
        description="Run a PyOpenGL program unchanged: its imports of OpenGL, OpenGL.GL, "
                    "OpenGL.GLU, OpenGL.GLUT... get fixedfunc.  GLUT opens a window when "
                    "there is a display, else runs headless.")
    how = p.add_mutually_exclusive_group()
    how.add_argument("--headless", action="store_true",
                     help="no window: reshape, display, then idle and timers on a virtual "
                          "clock (the default when there is no display)")
    how.add_argument("--window", action="store_true", help="a glfw window (needs a display)")
    p.add_argument("--frames", type=_positive, default=None, metavar="N",
                   help="end after N frames (default: 1 headless, no limit in a window)")
    p.add_argument("--out", metavar="PATH",
                   help="write frames as PNG: every frame with {frame} in PATH "
                        "(shot-{frame:03d}.png), else the last one")
    p.add_argument("--size", type=_size, default=None, metavar="WxH",
                   help="the first window's size instead of the program's")
    p.add_argument("--backend", choices=["auto", "egl", "osmesa"], default="auto",
                   help="headless backend")
    p.add_argument("--seed", type=int, default=None, help="seed random and numpy.random")
    p.add_argument("script", metavar="SCRIPT")
    p.add_argument("args", nargs=argparse.REMAINDER, metavar="ARGS",
                   help="the program's own arguments (sys.argv[1:])")
    p.set_defaults(func=_run)
    p = sub.add_parser("check", help="list the GL, GLU and GLUT names a program uses that "
                                     "fixedfunc lacks, without running it")
    p.add_argument("scripts", nargs="+", metavar="SCRIPT")
    p.set_defaults(func=_check)
    p = sub.add_parser(
        "demo", help="the interactive lighting demo, or another demo by name (--list)",
        description="Run a demo: the lighting demo (the default) or one of the GLUT "
                    "programs of demos/, in a window when there is a display.")
    p.add_argument("name", nargs="?", default="lighting", metavar="NAME")
    p.add_argument("--list", action="store_true", help="list the demos and what they show")
    how = p.add_mutually_exclusive_group()
    how.add_argument("--headless", action="store_true", help="no window (see `run --help`)")
    how.add_argument("--window", action="store_true", help="a glfw window (needs a display)")
    p.add_argument("--frames", type=_positive, default=None, metavar="N",
                   help="end after N frames (default: 1 headless, no limit in a window)")
    p.add_argument("--out", metavar="PATH", help="write frames as PNG, as `run --out`")
    p.add_argument("--size", type=_size, default=None, metavar="WxH", help="the window's size")
    p.add_argument("--backend", choices=["auto", "egl", "osmesa"], default="auto",
                   help="headless backend")
    p.add_argument("--keys", metavar="KEYS", default=None,
                   help="lighting demo: press these keys one per frame, after the first")
    p.set_defaults(func=_demo)
    args = parser.parse_args(argv)
    import fixedfunc
    try:
        return args.func(args)
    except fixedfunc.BackendUnavailable as exc:
        print(f"fixedfunc: {exc}", file=sys.stderr)
        return 1


if __name__ == "__main__":
    sys.exit(main())
