"""``fixedfunc demo [NAME]``: the interactive lighting demo and the demo registry.

The default demo, ``lighting``, is this file: a PyOpenGL + GLUT program of
the classic kind (``import OpenGL.GL as gl``...), so ``fixedfunc demo`` runs
it through ``fixedfunc run``'s import hook on fixedfunc.glut (a glfw window
when there is a display, else headless), and the tests run the very same file
on real PyOpenGL + freeglut + Mesa (``tests/glut_reference.py``).

A teapot, a torus, an open tube and three spheres under up to eight lights.

    f g p s   flat, Gouraud, Phong (glShadeModel(GL_PHONG_WIN)), the lecture's
              GLSL Phong shader (light 1 only, as the lecture wrote it)
    1 - 8     toggle a light          m / M   next / previous Red Book material
    v         local viewer            t       two-sided lighting (the tube's inside)
    o         light 1 as a spot       c       color material (a color per object)
    h         the help lines          r       reset the view
    drag      rotate (arcball, quaternions)   wheel (buttons 3/4), + -   zoom
    Esc       quit

``--keys KEYS`` (after the demo's name on the command line) presses KEYS one
per frame, after the first: ``fixedfunc demo --headless --frames 3 --out
'f{frame}.png' --keys 1p`` writes the scene, then light 1 off, then Phong.

The other demos are the GLUT programs in ``demos/`` (shipped in the wheel as
``fixedfunc.demos``); :data:`DEMOS` names them all.
"""
import math
import sys
import time
from pathlib import Path

#: name -> one-line description; ``lighting`` is this file, the others demos/NAME.py.
DEMOS = {
    "lighting": "teapot, torus and spheres under 8 lights: flat, Gouraud, Phong, GLSL; "
                "arcball, Red Book materials",
    "light": "the Red Book's light.c: one lit sphere",
    "material": "the Red Book's material.c: twelve spheres, ambient x specular x emission",
    "colormat": "the Red Book's colormat.c: glColorMaterial, mouse buttons change the color",
    "movelight": "the Red Book's movelight.c: a light moved by a rotation (click to move it)",
    "spot": "a spotlight over a tessellated floor: cutoff, exponent and aim on keys",
    "shading": "flat, Gouraud and Phong side by side on a coarse sphere",
    "glsl_phong": "the lecture's GLSL Phong shaders (typos fixed) on a teapot",
    "teapots": "the Red Book's teapots.c: 24 materials (emerald ... yellow rubber)",
    "trackball": "a quaternion arcball: drag to rotate, it keeps spinning when let go",
    "checker": "the Red Book's checker.c: a checkerboard texture on two quads (GL_DECAL)",
    "texsub": "the Red Book's texsub.c: glTexSubImage2D replaces part of the texture (s, r)",
    "mipmap": "the Red Book's mipmap.c: six mip levels of six colors on a receding quad",
    "texbind": "the Red Book's texbind.c: two texture objects, one bound per quad",
    "wrap": "the Red Book's wrap.c: GL_REPEAT and GL_CLAMP on s and t (s S t T)",
    "texgen": "the Red Book's texgen.c: texgen stripes on a teapot, object/eye linear (e o s x)",
    "cubemap": "the Red Book's cubemap.c: a cube map on a sphere, GL_NORMAL_MAP texgen (f b r n)",
    "multitex": "the Red Book's multitex.c: two texture units modulated on one triangle",
}
DEFAULT = "lighting"


def demo_dir():
    """The folder holding demos/*.py: the checkout's, else the installed fixedfunc.demos."""
    from fixedfunc.program import package_data_dir
    return Path(str(package_data_dir("fixedfunc.demos", "demos", "light.py")))


def demo_path(name):
    """The program file ``fixedfunc demo NAME`` runs (KeyError for an unknown name)."""
    if name not in DEMOS:
        raise KeyError(name)
    if name == "lighting":
        return Path(__file__).resolve()
    return demo_dir() / f"{name}.py"


def list_demos(file=sys.stdout):
    width = max(map(len, DEMOS))
    for name, text in DEMOS.items():
        print(f"{name:<{width}}  {text}", file=file)


# -- the lighting demo ---------------------------------------------------------------------
def _phong_win(gl):
    """glShadeModel's per-pixel mode (WIN_phong_shading): fixedfunc's GL module
    has it, PyOpenGL's only in OpenGL.GL.WIN.phong_shading.  (This file runs as
    a program, on either: no import of fixedfunc's own modules here.)"""
    value = getattr(gl, "GL_PHONG_WIN", None)
    if value is None:
        from OpenGL.GL.WIN.phong_shading import GL_PHONG_WIN as value
    return value


#: The Red Book's teapots.c materials: name, ambient, diffuse, specular, shininess
#: (teapots.c's "shine", times 128 as renderTeapot passes it to glMaterialf).
MATERIALS = [
    ("emerald", (0.0215, 0.1745, 0.0215), (0.07568, 0.61424, 0.07568),
     (0.633, 0.727811, 0.633), 0.6),
    ("jade", (0.135, 0.2225, 0.1575), (0.54, 0.89, 0.63), (0.316228, 0.316228, 0.316228), 0.1),
    ("obsidian", (0.05375, 0.05, 0.06625), (0.18275, 0.17, 0.22525),
     (0.332741, 0.328634, 0.346435), 0.3),
    ("pearl", (0.25, 0.20725, 0.20725), (1.0, 0.829, 0.829), (0.296648, 0.296648, 0.296648),
     0.088),
    ("ruby", (0.1745, 0.01175, 0.01175), (0.61424, 0.04136, 0.04136),
     (0.727811, 0.626959, 0.626959), 0.6),
    ("turquoise", (0.1, 0.18725, 0.1745), (0.396, 0.74151, 0.69102),
     (0.297254, 0.30829, 0.306678), 0.1),
    ("brass", (0.329412, 0.223529, 0.027451), (0.780392, 0.568627, 0.113725),
     (0.992157, 0.941176, 0.807843), 0.21794872),
    ("bronze", (0.2125, 0.1275, 0.054), (0.714, 0.4284, 0.18144),
     (0.393548, 0.271906, 0.166721), 0.2),
    ("chrome", (0.25, 0.25, 0.25), (0.4, 0.4, 0.4), (0.774597, 0.774597, 0.774597), 0.6),
    ("copper", (0.19125, 0.0735, 0.0225), (0.7038, 0.27048, 0.0828),
     (0.256777, 0.137622, 0.086014), 0.1),
    ("gold", (0.24725, 0.1995, 0.0745), (0.75164, 0.60648, 0.22648),
     (0.628281, 0.555802, 0.366065), 0.4),
    ("silver", (0.19225, 0.19225, 0.19225), (0.50754, 0.50754, 0.50754),
     (0.508273, 0.508273, 0.508273), 0.4),
    ("black plastic", (0.0, 0.0, 0.0), (0.01, 0.01, 0.01), (0.50, 0.50, 0.50), 0.25),
    ("cyan plastic", (0.0, 0.1, 0.06), (0.0, 0.50980392, 0.50980392),
     (0.50196078, 0.50196078, 0.50196078), 0.25),
    ("green plastic", (0.0, 0.0, 0.0), (0.1, 0.35, 0.1), (0.45, 0.55, 0.45), 0.25),
    ("red plastic", (0.0, 0.0, 0.0), (0.5, 0.0, 0.0), (0.7, 0.6, 0.6), 0.25),
    ("white plastic", (0.0, 0.0, 0.0), (0.55, 0.55, 0.55), (0.70, 0.70, 0.70), 0.25),
    ("yellow plastic", (0.0, 0.0, 0.0), (0.5, 0.5, 0.0), (0.60, 0.60, 0.50), 0.25),
    ("black rubber", (0.02, 0.02, 0.02), (0.01, 0.01, 0.01), (0.4, 0.4, 0.4), 0.078125),
    ("cyan rubber", (0.0, 0.05, 0.05), (0.4, 0.5, 0.5), (0.04, 0.7, 0.7), 0.078125),
    ("green rubber", (0.0, 0.05, 0.0), (0.4, 0.5, 0.4), (0.04, 0.7, 0.04), 0.078125),
    ("red rubber", (0.05, 0.0, 0.0), (0.5, 0.4, 0.4), (0.7, 0.04, 0.04), 0.078125),
    ("white rubber", (0.05, 0.05, 0.05), (0.5, 0.5, 0.5), (0.7, 0.7, 0.7), 0.078125),
    ("yellow rubber", (0.05, 0.05, 0.0), (0.5, 0.5, 0.4), (0.7, 0.7, 0.04), 0.078125),
]

# The eight lights, in eye space around the scene's centre (set after the
# view's translation, before the arcball's rotation, so they stay put while
# the objects turn): position, diffuse, specular, attenuation (k0, k1, k2).
LIGHTS = [
    ((-1.0, 1.5, 2.0, 0.0), (1.0, 1.0, 1.0), (1.0, 1.0, 1.0), (1.0, 0.0, 0.0)),
    ((3.0, 2.0, 3.0, 1.0), (0.9, 0.6, 0.3), (0.6, 0.5, 0.4), (1.0, 0.05, 0.0)),
    ((2.0, -1.0, -2.0, 0.0), (0.3, 0.4, 0.9), (0.3, 0.4, 0.9), (1.0, 0.0, 0.0)),
    ((-3.0, -1.0, 2.0, 1.0), (0.9, 0.1, 0.1), (0.8, 0.2, 0.2), (1.0, 0.0, 0.02)),
    ((0.0, -3.0, 2.0, 1.0), (0.1, 0.8, 0.2), (0.2, 0.8, 0.2), (1.0, 0.0, 0.02)),
    ((3.0, -2.0, 1.0, 1.0), (0.2, 0.3, 1.0), (0.2, 0.3, 1.0), (1.0, 0.0, 0.02)),
    ((-2.0, 3.0, -1.0, 1.0), (0.8, 0.2, 0.8), (0.6, 0.2, 0.6), (1.0, 0.0, 0.0)),
    ((0.0, 0.0, 4.0, 1.0), (0.6, 0.6, 0.1), (0.3, 0.3, 0.1), (1.0, 0.1, 0.0)),
]
# 'o': light 1 becomes a spot from above the front, aimed at the teapot.
SPOT = ((0.0, 3.5, 3.0, 1.0), (0.0, -3.15, -3.0), 20.0, 10.0)  # position, direction, cutoff, exp

# Each object: its glColor under color material (ambient and diffuse of the front).
COLORS = {"teapot": (0.9, 0.3, 0.2), "torus": (0.2, 0.7, 0.3), "tube": (0.3, 0.4, 0.9),
          "sphere0": (0.9, 0.8, 0.2), "sphere1": (0.2, 0.8, 0.9), "sphere2": (0.8, 0.3, 0.8)}
# The back faces' material, seen inside the tube with two-sided lighting.
BACK_AMBIENT, BACK_DIFFUSE = (0.15, 0.05, 0.15, 1.0), (0.7, 0.2, 0.7, 1.0)


def lecture_shaders():
    """The lecture's GLSL Phong shaders, typos fixed: VERTEX_SHADER and
    FRAGMENT_SHADER of demos/glsl_phong.py (read, not run; the fixes are
    listed there)."""
    import ast
    tree = ast.parse((demo_dir() / "glsl_phong.py").read_text())
    found = {}
    for node in tree.body:
        if isinstance(node, ast.Assign) and len(node.targets) == 1 and \
                getattr(node.targets[0], "id", None) in ("VERTEX_SHADER", "FRAGMENT_SHADER"):
            found[node.targets[0].id] = ast.literal_eval(node.value)
    return found["VERTEX_SHADER"], found["FRAGMENT_SHADER"]


SHADINGS = {"f": "flat", "g": "Gouraud", "p": "Phong", "s": "GLSL"}
HELP = ["f g p s: flat, Gouraud, Phong, GLSL   1-8: lights   m M: material   r: reset",
        "v: local viewer  t: two-sided  o: spot  c: color material  drag: rotate  "
        "wheel: zoom  h: help  Esc: quit"]


class LightingDemo:
    """The lighting demo on the GL, GLU and GLUT modules it is given (PyOpenGL's
    OpenGL.GL, OpenGL.GLU and OpenGL.GLUT, or fixedfunc's)."""

    def __init__(self, gl, glu, glut):
        from fixedfunc.quaternion import Arcball, Quaternion
        self.gl, self.glu, self.glut = gl, glu, glut
        self.initial = Quaternion.from_axis_angle((1.0, 0.0, 0.0), 20.0) * \
            Quaternion.from_axis_angle((0.0, 1.0, 0.0), -15.0)
        self.ball = Arcball(640, 480, orientation=self.initial)
        self.shading = "Gouraud"
        self.lights = [True, True, True, False, False, False, False, False]
        self.local_viewer = self.two_side = self.spot = self.color_material = False
        self.material = 6  # brass
        self.help = True
        self.distance = 8.0
        self.size = (640, 480)
        self.notes = {}  # what this GL lacks: shading -> why
        self.program = None
        self.keys = []
        self.frame_ms = None
        self.dragging = False

    # -- set-up ----------------------------------------------------------------------------
    def start(self, argv):
        """glutInit, the window, the GL state and the callbacks (no main loop)."""
        gl, glut = self.gl, self.glut
        args = glut.glutInit(argv)
        args = [a.decode() if isinstance(a, bytes) else a for a in args]
        if "--keys" in args:
            i = args.index("--keys")
            self.keys = list(args[i + 1]) if i + 1 < len(args) else []
        glut.glutInitDisplayMode(glut.GLUT_DOUBLE | glut.GLUT_RGB | glut.GLUT_DEPTH)
        glut.glutInitWindowSize(640, 480)
        glut.glutInitWindowPosition(0, 0)
        self.window = glut.glutCreateWindow(b"fixedfunc demo: lighting")
        self.init_gl()
        glut.glutDisplayFunc(self.display)
        glut.glutReshapeFunc(self.reshape)
        glut.glutKeyboardFunc(self.keyboard)
        glut.glutMouseFunc(self.mouse)
        glut.glutMotionFunc(self.motion)
        if self.keys:
            glut.glutIdleFunc(self.press_next_key)

    def main(self, argv):
        self.start(argv)
        self.glut.glutMainLoop()

    def init_gl(self):
        gl, glu, glut = self.gl, self.glu, self.glut
        gl.glClearColor(0.08, 0.09, 0.12, 1.0)
        gl.glEnable(gl.GL_NORMALIZE)  # the teapot and tube are drawn scaled
        for i, (_, diffuse, specular, att) in enumerate(LIGHTS):
            light = gl.GL_LIGHT0 + i
            gl.glLightfv(light, gl.GL_AMBIENT, [0.0, 0.0, 0.0, 1.0])
            gl.glLightfv(light, gl.GL_DIFFUSE, [*diffuse, 1.0])
            gl.glLightfv(light, gl.GL_SPECULAR, [*specular, 1.0])
            gl.glLightf(light, gl.GL_CONSTANT_ATTENUATION, att[0])
            gl.glLightf(light, gl.GL_LINEAR_ATTENUATION, att[1])
            gl.glLightf(light, gl.GL_QUADRATIC_ATTENUATION, att[2])
        gl.glMaterialfv(gl.GL_BACK, gl.GL_AMBIENT, BACK_AMBIENT)
        gl.glMaterialfv(gl.GL_BACK, gl.GL_DIFFUSE, BACK_DIFFUSE)
        gl.glColorMaterial(gl.GL_FRONT, gl.GL_AMBIENT_AND_DIFFUSE)
        self.lists = {}
        quad = glu.gluNewQuadric()

        def teapot():  # freeglut's teapot winds its front faces clockwise (teapots.c's
            gl.glFrontFace(gl.GL_CW)  # glFrontFace(GL_CW)), which two-sided lighting sees
            glut.glutSolidTeapot(0.8)
            gl.glFrontFace(gl.GL_CCW)
        for name, draw in (("teapot", teapot),
                           ("torus", lambda: glut.glutSolidTorus(0.22, 0.6, 24, 48)),
                           ("tube", lambda: glu.gluCylinder(quad, 0.45, 0.45, 1.1, 32, 4)),
                           ("sphere", lambda: glut.glutSolidSphere(0.5, 32, 16))):
            self.lists[name] = gl.glGenLists(1)
            gl.glNewList(self.lists[name], gl.GL_COMPILE)
            draw()
            gl.glEndList()
        glu.gluDeleteQuadric(quad)

    def glsl_program(self):
        """The lecture's shaders, compiled once; None (and a note) where GLSL is missing."""
        if self.program is not None or "GLSL" in self.notes:
            return self.program
        gl = self.gl
        try:
            shaders = []
            vertex, fragment = lecture_shaders()
            for kind, source in ((gl.GL_VERTEX_SHADER, vertex), (gl.GL_FRAGMENT_SHADER, fragment)):
                shader = gl.glCreateShader(kind)
                gl.glShaderSource(shader, source)
                gl.glCompileShader(shader)
                if not gl.glGetShaderiv(shader, gl.GL_COMPILE_STATUS):
                    raise RuntimeError(gl.glGetShaderInfoLog(shader))
                shaders.append(shader)
            program = gl.glCreateProgram()
            for shader in shaders:
                gl.glAttachShader(program, shader)
            gl.glLinkProgram(program)
            if not gl.glGetProgramiv(program, gl.GL_LINK_STATUS):
                raise RuntimeError(gl.glGetProgramInfoLog(program))
            self.program = program
        except (AttributeError, RuntimeError, gl.GLError) as exc:
            self.notes["GLSL"] = f"no GLSL here ({type(exc).__name__}), Gouraud shown"
        return self.program

    # -- callbacks -------------------------------------------------------------------------
    def reshape(self, w, h):
        gl, glu = self.gl, self.glu
        h = max(h, 1)
        self.size = (w, h)
        self.ball.resize(max(w, 1), h)
        gl.glViewport(0, 0, w, h)
        gl.glMatrixMode(gl.GL_PROJECTION)
        gl.glLoadIdentity()
        glu.gluPerspective(35.0, w / h, 1.0, 40.0)
        gl.glMatrixMode(gl.GL_MODELVIEW)

    def apply_state(self):
        gl = self.gl
        gl.glEnable(gl.GL_DEPTH_TEST)
        gl.glEnable(gl.GL_LIGHTING)
        for i, on in enumerate(self.lights):
            (gl.glEnable if on else gl.glDisable)(gl.GL_LIGHT0 + i)
        gl.glLightModeli(gl.GL_LIGHT_MODEL_LOCAL_VIEWER, int(self.local_viewer))
        gl.glLightModeli(gl.GL_LIGHT_MODEL_TWO_SIDE, int(self.two_side))
        _, ambient, diffuse, specular, shine = MATERIALS[self.material]
        gl.glDisable(gl.GL_COLOR_MATERIAL)
        gl.glMaterialfv(gl.GL_FRONT, gl.GL_AMBIENT, [*ambient, 1.0])
        gl.glMaterialfv(gl.GL_FRONT, gl.GL_DIFFUSE, [*diffuse, 1.0])
        gl.glMaterialfv(gl.GL_FRONT, gl.GL_SPECULAR, [*specular, 1.0])
        gl.glMaterialf(gl.GL_FRONT, gl.GL_SHININESS, shine * 128.0)
        if self.color_material:
            gl.glEnable(gl.GL_COLOR_MATERIAL)
        shading = self.shading
        if shading == "GLSL" and self.glsl_program() is None:
            shading = "Gouraud"
        if shading == "Phong" and "Phong" not in self.notes:
            try:
                gl.glShadeModel(_phong_win(gl))
            except gl.GLError:
                self.notes["Phong"] = "GL_PHONG_WIN unsupported here, Gouraud shown"
        if shading == "Phong" and "Phong" in self.notes:
            shading = "Gouraud"
        if shading != "Phong":
            gl.glShadeModel(gl.GL_FLAT if shading == "flat" else gl.GL_SMOOTH)
        if shading == "GLSL":
            gl.glUseProgram(self.program)

    def place_lights(self):
        gl = self.gl
        for i, (position, *_rest) in enumerate(LIGHTS):
            light = gl.GL_LIGHT0 + i
            if i == 0 and self.spot:
                position, direction, cutoff, exponent = SPOT
                gl.glLightfv(light, gl.GL_SPOT_DIRECTION, direction)
                gl.glLightf(light, gl.GL_SPOT_CUTOFF, cutoff)
                gl.glLightf(light, gl.GL_SPOT_EXPONENT, exponent)
            elif i == 0:
                gl.glLightf(light, gl.GL_SPOT_CUTOFF, 180.0)
            gl.glLightfv(light, gl.GL_POSITION, position)

    def draw_object(self, name, list_name=None):
        if self.color_material:
            self.gl.glColor3f(*COLORS[name])
        self.gl.glCallList(self.lists[list_name or name])

    def draw_scene(self):
        gl = self.gl
        gl.glPushMatrix()
        gl.glTranslatef(0.0, 0.35, 0.0)
        self.draw_object("teapot")
        gl.glPopMatrix()
        gl.glPushMatrix()
        gl.glTranslatef(-2.1, 0.35, 0.0)
        gl.glRotatef(25.0, 1.0, 0.0, 0.0)
        self.draw_object("torus")
        gl.glPopMatrix()
        gl.glPushMatrix()
        gl.glTranslatef(2.1, 0.0, 0.3)
        gl.glRotatef(-40.0, 1.0, 0.0, 0.0)
        self.draw_object("tube")
        gl.glPopMatrix()
        for i, x in enumerate((-1.5, 0.0, 1.5)):
            gl.glPushMatrix()
            gl.glTranslatef(x, -1.4, 0.0)
            self.draw_object(f"sphere{i}", "sphere")
            gl.glPopMatrix()

    def status(self):
        shading = self.shading
        note = self.notes.get(shading)
        name = MATERIALS[self.material][0]
        on = " ".join(str(i + 1) for i, lit in enumerate(self.lights) if lit) or "none"
        first = f"{shading}{' (' + note + ')' if note else ''}  -  {name}  -  lights: {on}"
        flags = [f"local viewer {'on' if self.local_viewer else 'off'}",
                 f"two-sided {'on' if self.two_side else 'off'}",
                 f"spot {'on' if self.spot else 'off'}",
                 f"color material {'on' if self.color_material else 'off'}"]
        return [first, "   ".join(flags)]

    def draw_text(self, lines, font, x, y, step):
        gl, glut = self.gl, self.glut
        for line in lines:
            gl.glWindowPos2i(x, y)
            for ch in line:
                glut.glutBitmapCharacter(font, ord(ch))
            y += step

    def display(self):
        gl, glut = self.gl, self.glut
        t0 = time.perf_counter()
        gl.glClear(gl.GL_COLOR_BUFFER_BIT | gl.GL_DEPTH_BUFFER_BIT)
        self.apply_state()
        gl.glLoadIdentity()
        gl.glTranslatef(0.0, 0.0, -self.distance)
        self.place_lights()
        gl.glMultMatrixf(self.ball.matrix())
        self.draw_scene()
        if self.program is not None:
            gl.glUseProgram(0)
        gl.glDisable(gl.GL_LIGHTING)
        gl.glDisable(gl.GL_DEPTH_TEST)
        w, h = self.size
        gl.glColor3f(1.0, 0.95, 0.7)
        self.draw_text(self.status()[::-1], glut.GLUT_BITMAP_HELVETICA_12, 6, h - 32, 16)
        if self.help:
            gl.glColor3f(0.7, 0.8, 0.9)
            self.draw_text(HELP[::-1], glut.GLUT_BITMAP_HELVETICA_10, 6, 6, 13)
        glut.glutSwapBuffers()
        # The title shows the mode and the time the last frame took (drawing
        # and swap); it is not in the picture, so frames stay reproducible.
        self.frame_ms = (time.perf_counter() - t0) * 1000.0
        glut.glutSetWindowTitle(f"fixedfunc demo: {self.shading}, "
                                f"{MATERIALS[self.material][0]} - {self.frame_ms:.1f} ms"
                                .encode())

    def keyboard(self, key, x, y):
        if isinstance(key, int):
            key = bytes([key])
        k = key.decode("latin-1")
        if k == "\x1b":
            sys.exit(0)
        if k in SHADINGS:
            self.shading = SHADINGS[k]
        elif k in "12345678":
            self.lights[int(k) - 1] = not self.lights[int(k) - 1]
        elif k == "v":
            self.local_viewer = not self.local_viewer
        elif k == "t":
            self.two_side = not self.two_side
        elif k == "o":
            self.spot = not self.spot
        elif k == "c":
            self.color_material = not self.color_material
        elif k == "m":
            self.material = (self.material + 1) % len(MATERIALS)
        elif k == "M":
            self.material = (self.material - 1) % len(MATERIALS)
        elif k == "h":
            self.help = not self.help
        elif k == "r":
            self.ball.reset(self.initial)
            self.distance = 8.0
        elif k in "+=":
            self.zoom(-1)
        elif k in "-_":
            self.zoom(1)
        else:
            return
        self.glut.glutPostRedisplay()

    def zoom(self, steps):
        self.distance = min(max(self.distance * (1.1 ** steps), 3.0), 25.0)

    def mouse(self, button, state, x, y):
        glut = self.glut
        if button == glut.GLUT_LEFT_BUTTON:
            if state == glut.GLUT_DOWN:
                self.ball.press(x, y)
                self.dragging = True
            else:
                self.ball.release(x, y)
                self.dragging = False
                glut.glutPostRedisplay()
        elif button in (3, 4) and state == glut.GLUT_DOWN:  # freeglut's wheel, up and down
            self.zoom(-1 if button == 3 else 1)
            glut.glutPostRedisplay()

    def motion(self, x, y):
        if self.dragging:
            self.ball.drag(x, y)
            self.glut.glutPostRedisplay()

    def press_next_key(self):
        """``--keys``: one key per frame, after the first."""
        if not self.keys:
            self.glut.glutIdleFunc(None)
            return
        self.keyboard(self.keys.pop(0).encode("latin-1"), 0, 0)
        if not self.keys:
            self.glut.glutIdleFunc(None)


if __name__ == "__main__":
    # Run as a program: by ``fixedfunc demo`` (OpenGL is fixedfunc then), or on
    # PyOpenGL + freeglut as it is.
    import OpenGL.GL as _gl
    import OpenGL.GLU as _glu
    import OpenGL.GLUT as _glut
    LightingDemo(_gl, _glu, _glut).main(sys.argv)
