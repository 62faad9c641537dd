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
    from fixedfunc.run import OutputError, check_writable, save_png
    from fixedfunc.scenes import SCENES
    w, h = args.size
    try:
        check_writable(args.out)
    except OutputError as exc:
        print(f"fixedfunc render: {exc}", file=sys.stderr)
        return 1
    try:
        ctx = fixedfunc.headless(w, h, backend=args.backend, samples=args.samples)
    except ValueError as exc:  # a sample count over the context's limit
        print(f"fixedfunc render: {exc}", file=sys.stderr)
        return 2
    try:
        with ctx:
            SCENES[args.scene](gl, glu, w, h)
            try:
                save_png(ctx.read_array(), args.out, alpha=args.alpha)
            except OutputError as exc:
                print(f"fixedfunc render: {exc}", file=sys.stderr)
                return 1
    finally:
        ctx.release()
    print(f"wrote {args.out} ({w}x{h}, {ctx.backend}, scene {args.scene!r})")
    return 0


def _size(text):
    try:
        w, h = (int(v) for v in text.lower().split("x"))
    except ValueError:
        raise argparse.ArgumentTypeError(f"--size wants WIDTHxHEIGHT, not {text!r}") from None
    if w <= 0 or h <= 0:
        raise argparse.ArgumentTypeError(f"--size wants a positive WIDTHxHEIGHT, not {text!r}")
    return w, h


def _samples(text):
    try:
        n = int(text)
    except ValueError:
        n = -1
    if n < 0 or n & (n - 1):
        raise argparse.ArgumentTypeError(
            f"--samples wants 0 (no multisampling) or a power of two, not {text!r}")
    return n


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
                      size=args.size, backend=args.backend, seed=args.seed, alpha=args.alpha)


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
                      frames=args.frames, out=args.out, size=args.size, backend=args.backend,
                      alpha=args.alpha)


def _check(args):
    from fixedfunc.check import main as check_main
    return check_main(args.scripts)


class _Help(argparse.HelpFormatter):
    """Each option's default after its help, unless the help already says it
    or there is none to say (flags, options that default to nothing)."""

    def _get_help_string(self, action):
        text = action.help or ""
        if (action.default is None or action.default is False
                or action.default == argparse.SUPPRESS or "default" in text
                or not (action.option_strings or action.nargs in ("?", "*"))):
            return text
        return text + " (default: %(default)s)"


class _Parser(argparse.ArgumentParser):
    """Usage errors in one line, naming where the help is; defaults in the help."""

    def __init__(self, *args, **kwargs):
        kwargs.setdefault("formatter_class", _Help)
        super().__init__(*args, **kwargs)

    def error(self, message):
        print(f"{self.prog}: {message} (see `{self.prog} --help`)", file=sys.stderr)
        sys.exit(2)


_BACKEND_HELP = "headless backend: EGL (surfaceless), OSMesa, or auto (EGL, then OSMesa)"
_ALPHA_HELP = ("keep the framebuffer's alpha in the PNG (RGBA); by default it is opaque RGB, "
               "as a window shows it")


def build_parser():
    """The command line: every command and option with its help."""
    import fixedfunc
    from fixedfunc.scenes import DEFAULT, SCENES
    parser = _Parser(prog="fixedfunc",
                     description="OpenGL's fixed-function pipeline (GL 1.x-2.1, GLU, GLUT) "
                                 "on core-profile GL.  `fixedfunc COMMAND --help` tells more.")
    parser.add_argument("--version", action="version", version=f"fixedfunc {fixedfunc.__version__}")
    sub = parser.add_subparsers(dest="command", required=True, parser_class=_Parser,
                                metavar="COMMAND")
    p = sub.add_parser("info", help="backends, GL renderer and version, fixedfunc version",
                       description="List the backends that open here, with each one's "
                                   "GL_RENDERER and GL_VERSION; exit 1 when none does.")
    p.set_defaults(func=_info)
    p = sub.add_parser("render", help="render a demo scene headless to a PNG",
                       description="Render one of the built-in scenes headless and write it "
                                   "as a PNG.")
    p.add_argument("out", nargs="?", default="fixedfunc-demo.png", metavar="OUT",
                   help="the PNG to write (its folder is made if missing)")
    p.add_argument("--scene", choices=sorted(SCENES), default=DEFAULT, help="which scene")
    p.add_argument("--size", type=_size, default=(640, 480), metavar="WxH",
                   help="the image's width and height in pixels (default: 640x480)")
    p.add_argument("--backend", choices=["auto", "egl", "osmesa"], default="auto",
                   help=_BACKEND_HELP)
    p.add_argument("--samples", type=_samples, default=0, metavar="N",
                   help="multisample with N samples per pixel (0: off; 1, 2, 4, 8...)")
    p.add_argument("--alpha", action="store_true", help=_ALPHA_HELP)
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
    p.add_argument("--alpha", action="store_true", help=_ALPHA_HELP)
    p.add_argument("--size", type=_size, default=None, metavar="WxH",
                   help="the first window's size instead of the program's")
    p.add_argument("--backend", choices=["auto", "egl", "osmesa"], default="auto",
                   help=_BACKEND_HELP)
    p.add_argument("--seed", type=int, default=None, help="seed random and numpy.random")
    p.add_argument("script", metavar="SCRIPT", help="the program (a .py file)")
    p.add_argument("args", nargs=argparse.REMAINDER, metavar="ARGS",
                   help="the program's own arguments (sys.argv[1:])")
    p.set_defaults(func=_run)
    p = sub.add_parser("check", help="list the GL, GLU and GLUT names a program uses that "
                                     "fixedfunc lacks, without running it",
                       description="Read programs (without running them) and list the GL, "
                                   "GLU and GLUT names they use that fixedfunc lacks; exit 1 "
                                   "when any is missing.")
    p.add_argument("scripts", nargs="+", metavar="SCRIPT", help="the programs to read")
    p.set_defaults(func=_check)
    p = sub.add_parser(
        "demo", help="the interactive lighting demo, or another demo by name (--list)",
        description="Run a demo: the lighting demo (the default) or one of the GLUT "
                    "programs of demos/, in a window when there is a display.")
    p.add_argument("name", nargs="?", default="lighting", metavar="NAME",
                   help="which demo (`--list` names them)")
    p.add_argument("--list", action="store_true", help="list the demos and what they show")
    how = p.add_mutually_exclusive_group()
    how.add_argument("--headless", action="store_true", help="no window (see `run --help`)")
    how.add_argument("--window", action="store_true", help="a glfw window (needs a display)")
    p.add_argument("--frames", type=_positive, default=None, metavar="N",
                   help="end after N frames (default: 1 headless, no limit in a window)")
    p.add_argument("--out", metavar="PATH", help="write frames as PNG, as `run --out`")
    p.add_argument("--alpha", action="store_true", help=_ALPHA_HELP)
    p.add_argument("--size", type=_size, default=None, metavar="WxH", help="the window's size")
    p.add_argument("--backend", choices=["auto", "egl", "osmesa"], default="auto",
                   help=_BACKEND_HELP)
    p.add_argument("--keys", metavar="KEYS", default=None,
                   help="lighting demo: press these keys one per frame, after the first")
    p.set_defaults(func=_demo)
    return parser


def main(argv=None):
    import fixedfunc
    args = build_parser().parse_args(argv)
    try:
        return args.func(args)
    except fixedfunc.BackendUnavailable as exc:
        print(f"fixedfunc: {exc}", file=sys.stderr)
        return 1


if __name__ == "__main__":
    sys.exit(main())
