"""The ``fixedfunc`` command: ``info`` and ``render``."""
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


def main(argv=None):
    from fixedfunc.scenes import DEFAULT, SCENES
    parser = argparse.ArgumentParser(prog="fixedfunc", description=__doc__)
    sub = parser.add_subparsers(dest="command", required=True)
    p = sub.add_parser("info", help="backends, GL renderer and version, fixedfunc version")
    p.set_defaults(func=_info)
    p = sub.add_parser("render", help="render a demo scene headless to a PNG")
    p.add_argument("out", nargs="?", default="fixedfunc-demo.png")
    p.add_argument("--scene", choices=sorted(SCENES), default=DEFAULT)
    p.add_argument("--size", default="640x480")
    p.add_argument("--backend", choices=["auto", "egl", "osmesa"], default="auto")
    p.add_argument("--samples", type=int, default=0)
    p.set_defaults(func=_render)
    args = parser.parse_args(argv)
    import fixedfunc
    try:
        return args.func(args)
    except fixedfunc.BackendUnavailable as exc:
        print(f"fixedfunc: {exc}", file=sys.stderr)
        return 1


if __name__ == "__main__":
    sys.exit(main())
