"""GLSL programs of the GL 2.0/2.1 era (fixedfunc/glsl.py), against Mesa's
compatibility profile through PyOpenGL: the object API call by call (results,
their types, errors), and programs rendering the same pixels."""
import numpy as np
import pytest

from fixedfunc import testing

import geometry

VS = """varying vec3 N;
attribute vec4 extra;
void main() {
    N = gl_Normal + extra.xyz;
    gl_FrontColor = gl_Color;
    gl_Position = ftransform();
}
"""
FS = """varying vec3 N;
uniform vec4 tint;
uniform float scale[3];
void main() {
    gl_FragColor = gl_Color * tint * scale[2];
}
"""
BAD_FS = """// a comment
void main() {
    gl_FragColor = vec4(1.0)
}
"""


def _shape(value):
    """A result as comparable across the two: its type and value."""
    if isinstance(value, np.ndarray):
        return ("ndarray", str(value.dtype), value.tolist())
    if isinstance(value, tuple):
        return tuple(_shape(v) for v in value)
    if isinstance(value, np.generic):
        return (type(value).__name__, value.item())
    return (type(value).__name__, value)


def _recorder(GL):
    out = []

    def call(func, *args, log=False):
        name = func.__name__
        try:
            result = func(*args)
        except GL.GLError as exc:
            out.append((name, "GLError", int(exc.err)))
            return None
        except (IndexError, ValueError, TypeError, KeyError) as exc:
            out.append((name, type(exc).__name__))
            return None
        if log:  # driver text: its type, and whether there is any
            out.append((name, type(result).__name__, bool(result)))
        else:
            out.append((name, _shape(result)))
        return result
    return out, call


def _object_api(GL, GLU):
    out, call = _recorder(GL)
    vs = call(GL.glCreateShader, GL.GL_VERTEX_SHADER)
    call(GL.glCreateShader, GL.GL_TEXTURE_2D)  # bad type
    call(GL.glShaderSource, vs, VS)
    for pname in (GL.GL_COMPILE_STATUS, GL.GL_SHADER_TYPE, GL.GL_DELETE_STATUS,
                  GL.GL_SHADER_SOURCE_LENGTH, GL.GL_INFO_LOG_LENGTH):
        call(GL.glGetShaderiv, vs, pname)
    call(GL.glCompileShader, vs)
    call(GL.glGetShaderiv, vs, GL.GL_COMPILE_STATUS)
    call(GL.glGetShaderiv, vs, GL.GL_INFO_LOG_LENGTH)
    call(GL.glGetShaderInfoLog, vs)
    call(GL.glGetShaderSource, vs)
    fs = call(GL.glCreateShader, GL.GL_FRAGMENT_SHADER)
    call(GL.glShaderSource, fs, [FS[:20].encode(), FS[20:]])  # bytes and str pieces
    call(GL.glCompileShader, fs)
    call(GL.glGetShaderiv, fs, GL.GL_COMPILE_STATUS)
    call(GL.glGetShaderSource, fs)
    prog = call(GL.glCreateProgram)
    call(GL.glGetProgramInfoLog, prog)
    call(GL.glGetShaderiv, prog, GL.GL_COMPILE_STATUS)  # a program as a shader
    call(GL.glGetShaderiv, 999, GL.GL_COMPILE_STATUS)  # no such object
    call(GL.glGetShaderiv, vs, GL.GL_LINK_STATUS)  # bad pname
    call(GL.glGetProgramiv, vs, GL.GL_LINK_STATUS)  # a shader as a program
    call(GL.glGetProgramiv, prog, GL.GL_LINK_STATUS)
    call(GL.glUseProgram, prog)  # not linked
    call(GL.glUseProgram, 999)
    call(GL.glUseProgram, vs)
    call(GL.glGetUniformLocation, prog, "tint")  # not linked
    call(GL.glAttachShader, prog, vs)
    call(GL.glAttachShader, prog, vs)  # twice
    call(GL.glAttachShader, vs, prog)
    call(GL.glAttachShader, prog, 999)
    call(GL.glAttachShader, prog, fs)
    call(GL.glGetAttachedShaders, prog)
    call(GL.glGetProgramiv, prog, GL.GL_ATTACHED_SHADERS)
    call(GL.glBindAttribLocation, prog, 3, "extra")
    call(GL.glBindAttribLocation, prog, 99, "extra")
    call(GL.glBindAttribLocation, prog, 2, "gl_Vertex")
    call(GL.glLinkProgram, prog)
    for pname in (GL.GL_LINK_STATUS, GL.GL_ACTIVE_ATTRIBUTES, GL.GL_DELETE_STATUS,
                  GL.GL_VALIDATE_STATUS, GL.GL_INFO_LOG_LENGTH):
        call(GL.glGetProgramiv, prog, pname)
    call(GL.glGetProgramiv, prog, GL.GL_COMPILE_STATUS)
    call(GL.glValidateProgram, prog)
    call(GL.glGetProgramiv, prog, GL.GL_VALIDATE_STATUS)
    call(GL.glGetUniformLocation, prog, "nope")
    call(GL.glGetUniformLocation, prog, "gl_ModelViewProjectionMatrix")
    call(GL.glGetUniformLocation, prog, "")
    call(GL.glGetAttribLocation, prog, "extra")
    call(GL.glGetAttribLocation, prog, b"extra")
    call(GL.glGetAttribLocation, prog, "gl_Vertex")
    call(GL.glGetAttribLocation, prog, "nope")
    names = set()
    count = int(GL.glGetProgramiv(prog, GL.GL_ACTIVE_UNIFORMS))
    for i in range(count):
        name, size, gl_type = GL.glGetActiveUniform(prog, i)
        names.add((name, _shape(size), _shape(gl_type)))
    out.append(("uniforms", sorted(n for n in names if not n[0].startswith(b"gl_"))))
    call(GL.glGetActiveUniform, prog, count)
    attribs = set()
    for i in range(int(GL.glGetProgramiv(prog, GL.GL_ACTIVE_ATTRIBUTES))):
        name, size, gl_type = GL.glGetActiveAttrib(prog, i)
        attribs.add((name, _shape(size), _shape(gl_type)))
    out.append(("attributes", sorted(attribs)))
    call(GL.glGetActiveAttrib, prog, 99)
    call(GL.glGetIntegerv, GL.GL_CURRENT_PROGRAM)
    call(GL.glUseProgram, prog)
    call(GL.glGetIntegerv, GL.GL_CURRENT_PROGRAM)
    tint = GL.glGetUniformLocation(prog, "tint")
    scale = GL.glGetUniformLocation(prog, "scale")
    call(GL.glUniform4f, tint, 1.0, 0.5, 0.25, 1.0)
    params = np.zeros(4, np.float32)
    call(GL.glGetUniformfv, prog, tint, params)
    out.append(("tint", params.tolist()))
    call(GL.glUniform1f, tint, 1.0)  # wrong size
    call(GL.glUniform4i, tint, 1, 1, 1, 1)  # wrong type
    call(GL.glUniform4f, 9999, 1.0, 1.0, 1.0, 1.0)  # no such location
    call(GL.glUniform4f, -1, 1.0, 1.0, 1.0, 1.0)  # ignored
    call(GL.glUniform4fv, tint, 2, [1.0] * 8)  # count > 1 for a non-array
    call(GL.glUniform1fv, scale, 3, [0.5, 0.75, 1.0])
    call(GL.glUniform1fv, scale, -1, [0.5])
    call(GL.glUniform1fv, GL.glGetUniformLocation(prog, "scale[1]"), 5, [0.125] * 5)
    params = np.zeros(1, np.float32)
    call(GL.glGetUniformfv, prog, GL.glGetUniformLocation(prog, "scale[2]"), params)
    out.append(("scale[2]", params.tolist()))
    call(GL.glUniformMatrix4fv, tint, 1, False, np.eye(4))
    call(GL.glIsShader, vs)
    call(GL.glIsShader, prog)
    call(GL.glIsProgram, prog)
    call(GL.glIsProgram, 999)
    call(GL.glDeleteShader, prog)
    call(GL.glDeleteShader, 999)
    call(GL.glDeleteShader, 0)
    call(GL.glDeleteShader, vs)  # attached: deleted at detach
    call(GL.glIsShader, vs)
    call(GL.glGetShaderiv, vs, GL.GL_DELETE_STATUS)
    call(GL.glDetachShader, prog, vs)
    call(GL.glIsShader, vs)
    call(GL.glDetachShader, prog, fs)
    call(GL.glDetachShader, prog, fs)  # not attached
    call(GL.glDeleteProgram, prog)  # in use: deleted when no longer
    call(GL.glIsProgram, prog)
    call(GL.glGetProgramiv, prog, GL.GL_DELETE_STATUS)
    call(GL.glUseProgram, 0)
    call(GL.glIsProgram, prog)
    call(GL.glDeleteProgram, 999)
    call(GL.glDeleteProgram, fs)
    GL.glBegin(GL.GL_POINTS)
    call(GL.glCreateProgram)  # refused there, raised by glEnd
    call(GL.glEnd)
    return out


def test_object_api_matches_mesa(backend):
    expected = testing.run_mesa(_object_api)
    actual = testing.run_fixedfunc(_object_api, backend)
    for e, a in zip(expected, actual):
        assert e == a, (e, a)
    assert len(expected) == len(actual)


def _compile_bad(GL, GLU):
    sh = GL.glCreateShader(GL.GL_FRAGMENT_SHADER)
    GL.glShaderSource(sh, BAD_FS)
    GL.glCompileShader(sh)
    return int(GL.glGetShaderiv(sh, GL.GL_COMPILE_STATUS)), GL.glGetShaderInfoLog(sh)


def test_compile_error_names_the_users_line(backend):
    status, log = testing.run_mesa(_compile_bad)
    ours, our_log = testing.run_fixedfunc(_compile_bad, backend)
    assert status == ours == 0
    assert log and our_log
    assert b"0:4(1): error" in log  # (Mesa's: the line of the `}` after the missing `;`)
    assert our_log == log


LINK_VS = "varying vec3 q;\nvoid main() { q = vec3(1.0); gl_Position = gl_Vertex; }\n"
LINK_FS = "varying vec4 q;\nvoid main() { gl_FragColor = q; }\n"
NO_MAIN = "vec4 f() { return vec4(1.0); }\n"


def _link(sources):
    def run(GL, GLU):
        prog = GL.glCreateProgram()
        for kind, text in sources:
            sh = GL.glCreateShader(kind(GL))
            GL.glShaderSource(sh, text)
            GL.glCompileShader(sh)
            GL.glAttachShader(prog, sh)
        GL.glLinkProgram(prog)
        status = int(GL.glGetProgramiv(prog, GL.GL_LINK_STATUS))
        log = GL.glGetProgramInfoLog(prog)
        try:
            GL.glUseProgram(prog)
            used = 0
        except GL.GLError as exc:
            used = int(exc.err)
        return status, bool(log), used
    return run


def _vertex(GL):
    return GL.GL_VERTEX_SHADER


def _fragment(GL):
    return GL.GL_FRAGMENT_SHADER


@pytest.mark.parametrize("sources", [
    [(_vertex, LINK_VS), (_fragment, LINK_FS)],  # a varying's types differ
    [(_vertex, LINK_VS), (_fragment, NO_MAIN)],  # no main
    [(_vertex, LINK_VS), (_fragment, BAD_FS)],  # a shader that did not compile
], ids=["varying-type", "no-main", "uncompiled"])
def test_link_errors(backend, sources):
    expected = testing.run_mesa(_link(sources))
    assert expected == (0, True, 0x0502)
    assert testing.run_fixedfunc(_link(sources), backend) == expected


def test_link_without_shaders_is_fixed_function(check):
    """The compatibility profile links a program with no shaders; using it
    draws with the fixed-function pipeline."""
    def scene(GL, GLU):
        prog = GL.glCreateProgram()
        GL.glLinkProgram(prog)
        GL.glUseProgram(prog)
        GL.glBegin(GL.GL_TRIANGLES)
        GL.glColor3f(1.0, 0.5, 0.25)
        GL.glVertex2f(-0.8, -0.8)
        GL.glVertex2f(0.8, -0.6)
        GL.glVertex2f(0.0, 0.9)
        GL.glEnd()
    check(scene, 32, 32, max_off_fraction=0.0, off_threshold=0)


# -- rendering ----------------------------------------------------------------------
def _program(GL, vs=None, fs=None):
    prog = GL.glCreateProgram()
    for kind, text in ((GL.GL_VERTEX_SHADER, vs), (GL.GL_FRAGMENT_SHADER, fs)):
        if text is None:
            continue
        sh = GL.glCreateShader(kind)
        GL.glShaderSource(sh, text)
        GL.glCompileShader(sh)
        assert GL.glGetShaderiv(sh, GL.GL_COMPILE_STATUS), GL.glGetShaderInfoLog(sh)
        GL.glAttachShader(prog, sh)
    GL.glLinkProgram(prog)
    assert GL.glGetProgramiv(prog, GL.GL_LINK_STATUS), GL.glGetProgramInfoLog(prog)
    return prog


def _perspective(GL, GLU):
    GL.glMatrixMode(GL.GL_PROJECTION)
    GL.glLoadIdentity()
    GLU.gluPerspective(40.0, 1.0, 1.0, 10.0)
    GL.glMatrixMode(GL.GL_MODELVIEW)
    GL.glLoadIdentity()
    GL.glTranslatef(0.1, -0.2, -4.0)
    GL.glRotatef(30.0, 1.0, 0.5, 0.0)


def _quad_grid(GL, n=4):
    """Quads with per-vertex colors and normals."""
    GL.glBegin(GL.GL_QUADS)
    for i in range(n):
        for j in range(n):
            x0, y0 = -1 + 2 * i / n, -1 + 2 * j / n
            x1, y1 = x0 + 2 / n, y0 + 2 / n
            for x, y in ((x0, y0), (x1, y0), (x1, y1), (x0, y1)):
                GL.glColor3f((x + 1) / 2, (y + 1) / 2, 0.5)
                GL.glNormal3f(x * 0.5, y * 0.5, 1.0)
                GL.glVertex3f(x, y, 0.3 * x * y)
    GL.glEnd()


EXACT = dict(max_off_fraction=0.0, off_threshold=0)

# The lecture's Phong shaders (visual-appearance-lecture.txt), typos fixed:
# `vec4 Id = ...; Idiff = clamp(Idi, ...)` -> `vec4 Idiff = ...; Idiff =
# clamp(Idiff, ...)`, and the half vector `normalize(L+N)` -> `normalize(L+E)`.
PHONG_VS = """varying vec3 N;
varying vec3 v;
void main(void) {
v = vec3(gl_ModelViewMatrix * gl_Vertex);
N = normalize(gl_NormalMatrix * gl_Normal);
gl_Position = gl_ModelViewProjectionMatrix * gl_Vertex;
}
"""
SIMPLE_FS = """varying vec3 N;
varying vec3 v;
void main() {
vec3 n = normalize( N );
vec3 l = normalize(gl_LightSource[0].position.xyz - v);
gl_FragColor = max( dot(l,n),0.0 ) * gl_Color;
}
"""
PHONG_FS = """varying vec3 N;
varying vec3 v;
void main (void) {
vec3 L = normalize(gl_LightSource[0].position.xyz - v);
vec3 E = normalize(-v); // EyePos is (0,0,0)
vec3 H = normalize(L+E);
//calculate Ambient Term:
vec4 Iamb = gl_FrontLightProduct[0].ambient;
//calculate Diffuse Term:
vec4 Idiff = gl_FrontLightProduct[0].diffuse * max(dot(N,L), 0.0);
Idiff = clamp(Idiff, 0.0, 1.0);
// calculate Specular Term:
vec4 Ispec = gl_FrontLightProduct[0].specular
* pow(max(dot(H,E),0.0),0.3*gl_FrontMaterial.shininess);
Ispec = clamp(Ispec, 0.0, 1.0);
// write Total Color:
gl_FragColor = Iamb + Idiff + Ispec;
}
"""


def _lights(GL):
    GL.glLightfv(GL.GL_LIGHT0, GL.GL_POSITION, (1.0, 2.0, 2.0, 1.0))
    GL.glLightfv(GL.GL_LIGHT0, GL.GL_AMBIENT, (0.2, 0.1, 0.1, 1.0))
    GL.glLightfv(GL.GL_LIGHT0, GL.GL_DIFFUSE, (0.8, 0.7, 0.6, 1.0))
    GL.glLightfv(GL.GL_LIGHT0, GL.GL_SPECULAR, (0.9, 0.9, 0.8, 1.0))
    GL.glMaterialfv(GL.GL_FRONT, GL.GL_AMBIENT, (0.5, 0.4, 0.3, 1.0))
    GL.glMaterialfv(GL.GL_FRONT, GL.GL_DIFFUSE, (0.3, 0.6, 0.9, 1.0))
    GL.glMaterialfv(GL.GL_FRONT, GL.GL_SPECULAR, (0.7, 0.7, 0.7, 1.0))
    GL.glMaterialf(GL.GL_FRONT, GL.GL_SHININESS, 40.0)


# The simple fragment shader reads gl_Color, which the lecture's vertex
# shader never writes (undefined in GL; Mesa reads another varying's slot):
# the test's vertex shader writes it.
SIMPLE_VS = PHONG_VS.replace("gl_Position =", "gl_FrontColor = gl_Color;\ngl_Position =")


@pytest.mark.parametrize("vs, fs", [(SIMPLE_VS, SIMPLE_FS), (PHONG_VS, PHONG_FS)],
                         ids=["simple", "phong"])
def test_lecture_shaders(check, vs, fs):
    def scene(GL, GLU):
        GL.glEnable(GL.GL_DEPTH_TEST)
        _lights(GL)  # (under the identity modelview: eye coordinates)
        _perspective(GL, GLU)
        GL.glUseProgram(_program(GL, vs, fs))
        _quad_grid(GL, 6)
    check(scene, 48, 48, **EXACT)


def test_ftransform_is_invariant(check):
    """A ftransform() pass over a fixed-function pass with GL_EQUAL: no
    z-fighting, on Mesa and on fixedfunc."""
    vs = "void main() { gl_FrontColor = vec4(1.0, 0.0, 1.0, 1.0); gl_Position = ftransform(); }"
    fs = "void main() { gl_FragColor = gl_Color; }"

    def scene(GL, GLU):
        GL.glEnable(GL.GL_DEPTH_TEST)
        _perspective(GL, GLU)
        _quad_grid(GL, 5)
        GL.glDepthFunc(GL.GL_EQUAL)
        GL.glUseProgram(_program(GL, vs, fs))
        _quad_grid(GL, 5)
        GL.glUseProgram(0)
        GL.glDepthFunc(GL.GL_LEQUAL)
        GL.glTranslatef(0.0, 0.0, 0.5)
        GL.glBegin(GL.GL_TRIANGLES)  # back to fixed function
        GL.glColor3f(0.0, 1.0, 1.0)
        GL.glVertex2f(-0.5, -0.5)
        GL.glVertex2f(0.5, -0.5)
        GL.glVertex2f(0.0, 0.5)
        GL.glEnd()
    expected, actual = check(scene, 48, 48, **EXACT)
    magenta = (actual[..., 0] == 255) & (actual[..., 1] == 0) & (actual[..., 2] == 255)
    assert magenta.sum() > 500  # every fragment of the second pass passed GL_EQUAL


def test_orientation_and_fragcoord(check):
    """Right way up: gl_FragCoord counts from the bottom left, and front
    facing follows glFrontFace."""
    fs = """void main() {
        gl_FragColor = vec4(gl_FragCoord.x / 32.0, gl_FragCoord.y / 32.0,
                            gl_FrontFacing ? 1.0 : 0.25, 1.0);
    }"""

    def scene(GL, GLU):
        GL.glUseProgram(_program(GL, None, fs))
        GL.glBegin(GL.GL_TRIANGLES)
        GL.glVertex2f(-1.0, -1.0)
        GL.glVertex2f(0.9, -1.0)
        GL.glVertex2f(-1.0, 0.9)
        GL.glVertex2f(1.0, 1.0)  # clockwise
        GL.glVertex2f(1.0, -0.8)
        GL.glVertex2f(-0.8, 1.0)
        GL.glEnd()
    check(scene, 32, 32, **EXACT)


COLOR_VS = """void main() {
    gl_FrontColor = gl_Color;
    gl_BackColor = vec4(1.0) - gl_Color;
    gl_Position = ftransform();
}"""
COLOR_FS = "void main() { gl_FragColor = gl_Color; }"


@pytest.mark.parametrize("two_side", [False, True])
@pytest.mark.parametrize("flat", [False, True])
def test_color_varyings(check, two_side, flat):
    """gl_Color in the fragment stage: the back color on back faces only
    with GL_VERTEX_PROGRAM_TWO_SIDE; glShadeModel(GL_FLAT) flat-shades it."""
    def scene(GL, GLU):
        _perspective(GL, GLU)
        if two_side:
            GL.glEnable(GL.GL_VERTEX_PROGRAM_TWO_SIDE)
        if flat:
            GL.glShadeModel(GL.GL_FLAT)
        GL.glUseProgram(_program(GL, COLOR_VS, COLOR_FS))
        _quad_grid(GL, 3)
        GL.glRotatef(180.0, 0.0, 1.0, 0.0)
        GL.glTranslatef(0.5, 0.0, 0.5)
        _quad_grid(GL, 2)
    check(scene, 48, 48, **EXACT)


def test_single_stage_programs(check):
    """A vertex shader alone draws through the fixed-function fragment
    stage, a fragment shader alone after the fixed-function vertex stage
    (lit here)."""
    fs = "void main() { gl_FragColor = vec4(gl_Color.bgr, 1.0); }"

    def scene(GL, GLU):
        _perspective(GL, GLU)
        GL.glEnable(GL.GL_DEPTH_TEST)
        GL.glUseProgram(_program(GL, COLOR_VS, None))
        _quad_grid(GL, 3)
        GL.glEnable(GL.GL_LIGHTING)
        GL.glEnable(GL.GL_LIGHT0)
        _lights(GL)
        GL.glTranslatef(0.3, 0.3, 0.2)
        GL.glUseProgram(_program(GL, None, fs))
        _quad_grid(GL, 3)
    check(scene, 48, 48, **EXACT)


def test_programs_in_display_lists(check):
    """glUseProgram and glUniform compile into lists; glUseProgram(0) there
    goes back to fixed function."""
    fs = "uniform vec4 tint;\nvoid main() { gl_FragColor = gl_Color * tint; }"

    def scene(GL, GLU):
        _perspective(GL, GLU)
        prog = _program(GL, COLOR_VS, fs)
        tint = GL.glGetUniformLocation(prog, "tint")
        GL.glUseProgram(prog)
        lst = GL.glGenLists(1)
        GL.glNewList(lst, GL.GL_COMPILE)
        GL.glUseProgram(prog)
        GL.glUniform4f(tint, 1.0, 0.5, 0.25, 1.0)
        _quad_grid(GL, 2)
        GL.glUseProgram(0)
        GL.glEndList()
        GL.glUniform4f(tint, 0.0, 1.0, 0.0, 1.0)  # (compiled, not run: the list sets its own)
        GL.glUseProgram(0)
        GL.glCallList(lst)
        GL.glTranslatef(0.2, 0.2, 0.3)
        _quad_grid(GL, 2)  # fixed function after the list
    check(scene, 48, 48, **EXACT)


# -- the state uniforms, bit for bit --------------------------------------------------
def _matrix_terms(name):
    return [f"{name}[{c}][{r}]" for c in range(4) for r in range(4)]


_FORMS = ("", "Inverse", "Transpose", "InverseTranspose")
_LIGHT_FIELDS = [f"{f}.{c}" for f in ("ambient", "diffuse", "specular", "position", "halfVector")
                 for c in "xyzw"] + [f"spotDirection.{c}" for c in "xyz"] + [
    "spotExponent", "spotCutoff", "spotCosCutoff", "constantAttenuation", "linearAttenuation",
    "quadraticAttenuation"]
_MATERIAL_FIELDS = [f"{f}.{c}" for f in ("emission", "ambient", "diffuse", "specular")
                    for c in "xyzw"] + ["shininess"]
STATE_GROUPS = {
    "matrices": [t for m in ("ModelView", "Projection", "ModelViewProjection") for f in _FORMS
                 for t in _matrix_terms(f"gl_{m}Matrix{f}")]
,
    # (A shader of its own: with the other modelview forms in the same
    # shader, Mesa 22.3 reads gl_NormalMatrix's columns 1 and 2 from shifted
    # slots of its parameter storage.)
    "normal": [f"gl_NormalMatrix[{c}][{r}]" for c in range(3) for r in range(3)]
    + ["gl_NormalScale"],
    "texture": [t for f in _FORMS for t in _matrix_terms(f"gl_TextureMatrix{f}[0]")]
    + _matrix_terms("gl_TextureMatrix[1]"),
    "lights": [f"gl_LightSource[{i}].{f}" for i in range(8) for f in _LIGHT_FIELDS],
    "products": [f"gl_{s}LightProduct[{i}].{f}.{c}" for s in ("Front", "Back") for i in range(8)
                 for f in ("ambient", "diffuse", "specular") for c in "xyzw"]
    + [f"gl_{s}LightModelProduct.sceneColor.{c}" for s in ("Front", "Back") for c in "xyzw"]
    + [f"gl_LightModel.ambient.{c}" for c in "xyzw"],
    "misc": [f"gl_{s}Material.{f}" for s in ("Front", "Back") for f in _MATERIAL_FIELDS]
    + ["gl_DepthRange.near", "gl_DepthRange.far", "gl_DepthRange.diff"]
    + [f"gl_Point.{f}" for f in ("size", "sizeMin", "sizeMax", "fadeThresholdSize",
                                 "distanceConstantAttenuation", "distanceLinearAttenuation",
                                 "distanceQuadraticAttenuation")]
    + [f"gl_Fog.color.{c}" for c in "xyzw"] + ["gl_Fog.density", "gl_Fog.start", "gl_Fog.end",
                                               "gl_Fog.scale"]
    + [f"gl_ClipPlane[{i}].{c}" for i in range(8) for c in "xyzw"]
    + [f"gl_{k}Plane{p}[0].{c}" for k in ("Eye", "Object") for p in "STRQ" for c in "xyzw"]
    + [f"gl_TextureEnvColor[0].{c}" for c in "xyzw"],
}

_BITS_FS = """#version 130
#extension GL_ARB_shader_bit_encoding : require
// Each pixel shows the bits of one value, as RGBA bytes.
void main() {
    float v[{n}] = float[{n}]({terms});
    int i = int(gl_FragCoord.x) + 16 * int(gl_FragCoord.y);
    uint b = i < {n} ? floatBitsToUint(v[i]) : 0u;
    gl_FragColor = vec4(float(b >> 24u), float((b >> 16u) & 255u),
                        float((b >> 8u) & 255u), float(b & 255u)) / 255.0;
}
"""
_PLAIN_VS = "void main() { gl_Position = vec4(gl_Vertex.xy, 0.0, 1.0); }"


def _state_scene(terms):
    fs = _BITS_FS.replace("{n}", str(len(terms))).replace("{terms}", ", ".join(terms))

    def scene(GL, GLU):
        GL.glEnable(GL.GL_LIGHTING)
        GL.glEnable(GL.GL_LIGHT2)
        GL.glLightModelfv(GL.GL_LIGHT_MODEL_AMBIENT, (0.3, 0.2, 0.1, 0.9))
        # (Positions and directions set under the identity: fixedfunc's
        # lighting.py transforms them in double, Mesa in GLfloat.)
        GL.glLightfv(GL.GL_LIGHT1, GL.GL_POSITION, (0.3, 0.4, 1.0, 0.0))
        GL.glLightfv(GL.GL_LIGHT1, GL.GL_SPOT_DIRECTION, (0.1, -0.2, -1.0))
        GL.glLightf(GL.GL_LIGHT1, GL.GL_SPOT_CUTOFF, 33.0)
        GL.glLightf(GL.GL_LIGHT1, GL.GL_SPOT_EXPONENT, 7.0)
        GL.glLightfv(GL.GL_LIGHT1, GL.GL_DIFFUSE, (0.3, 0.6, 0.9, 0.7))
        GL.glLightfv(GL.GL_LIGHT2, GL.GL_POSITION, (1.0, 2.0, 3.0, 2.0))
        GL.glLightf(GL.GL_LIGHT2, GL.GL_LINEAR_ATTENUATION, 0.25)
        GL.glLightf(GL.GL_LIGHT2, GL.GL_QUADRATIC_ATTENUATION, 0.125)
        GL.glLightfv(GL.GL_LIGHT2, GL.GL_AMBIENT, (0.1, 0.2, 0.3, 0.4))
        GL.glLightfv(GL.GL_LIGHT2, GL.GL_SPECULAR, (0.7, 0.1, 0.3, 0.5))
        GL.glMaterialfv(GL.GL_FRONT, GL.GL_AMBIENT, (0.5, 0.4, 0.3, 0.2))
        GL.glMaterialfv(GL.GL_BACK, GL.GL_DIFFUSE, (0.3, 0.6, 0.9, 0.1))
        GL.glMaterialfv(GL.GL_FRONT_AND_BACK, GL.GL_SPECULAR, (0.7, 0.7, 0.6, 0.3))
        GL.glMaterialfv(GL.GL_BACK, GL.GL_EMISSION, (0.1, 0.0, 0.2, 0.6))
        GL.glMaterialf(GL.GL_FRONT, GL.GL_SHININESS, 40.0)
        GL.glLoadIdentity()
        GL.glTranslatef(0.3, -0.2, -3.0)
        GL.glRotatef(30.0, 1.0, 0.5, 0.2)
        GL.glScalef(1.5, 0.7, 1.1)
        GL.glMatrixMode(GL.GL_PROJECTION)
        GL.glFrustum(-1.0, 1.2, -0.9, 1.0, 1.5, 20.0)
        GL.glMatrixMode(GL.GL_TEXTURE)
        GL.glTranslatef(0.25, 0.5, 0.0)
        GL.glRotatef(15.0, 0.0, 0.0, 1.0)
        GL.glMatrixMode(GL.GL_MODELVIEW)
        GL.glDepthRange(0.2, 0.9)
        GL.glPointSize(3.5)
        GL.glUseProgram(_program(GL, _PLAIN_VS, fs))
        GL.glBegin(GL.GL_QUADS)
        for x, y in ((-1, -1), (1, -1), (1, 1), (-1, 1)):
            GL.glVertex2f(x, y)
        GL.glEnd()
    return scene


@pytest.mark.parametrize("group", sorted(STATE_GROUPS))
def test_state_uniforms(check, group):
    """Every built-in state uniform, its float bits compared to Mesa's."""
    terms = STATE_GROUPS[group]
    assert len(terms) <= 256
    expected, actual = check(_state_scene(terms), 16, 16, allow_blank=True, **EXACT)
    bits = lambda img: img[::-1].reshape(-1, 4)[:len(terms)]  # noqa: E731
    assert (bits(expected) != 0).any()
    diff = [t for t, e, a in zip(terms, bits(expected), bits(actual)) if (e != a).any()]
    assert not diff


# -- uniforms, generic attributes -------------------------------------------------------
ATTRIB_VS = """attribute vec4 tint;
attribute vec3 offset;
uniform mat4 warp;
uniform mat3 turn;
uniform vec2 shift[2];
uniform int pick;
void main() {
    vec4 p = warp * vec4(turn * gl_Vertex.xyz + offset, 1.0);
    gl_FrontColor = tint * (pick == 2 ? 1.0 : 0.5);
    gl_Position = p + vec4(shift[1], 0.0, 0.0);
}
"""


def test_uniforms_and_generic_attributes(check):
    """glUniform* in their forms (lists, numpy, ctypes; transposed
    matrices), generic attributes' current values (glVertexAttrib*, 4Nub),
    and attribute 0 as gl_Vertex."""
    import ctypes

    def scene(GL, GLU):
        prog = GL.glCreateProgram()
        for kind, text in ((GL.GL_VERTEX_SHADER, ATTRIB_VS), (GL.GL_FRAGMENT_SHADER, COLOR_FS)):
            sh = GL.glCreateShader(kind)
            GL.glShaderSource(sh, text)
            GL.glCompileShader(sh)
            GL.glAttachShader(prog, sh)
        GL.glBindAttribLocation(prog, 3, "tint")
        GL.glBindAttribLocation(prog, 5, "offset")
        GL.glLinkProgram(prog)
        GL.glUseProgram(prog)
        warp = np.array([[0.8, 0.1, 0.0, 0.05], [0.0, 0.9, 0.1, 0.0],
                         [0.0, 0.0, 1.0, 0.0], [0.0, 0.0, 0.0, 1.0]], np.float32)
        GL.glUniformMatrix4fv(GL.glGetUniformLocation(prog, "warp"), 1, GL.GL_TRUE, warp)
        turn = (ctypes.c_float * 9)(0.0, 1.0, 0.0, -1.0, 0.0, 0.0, 0.0, 0.0, 1.0)
        GL.glUniformMatrix3fv(GL.glGetUniformLocation(prog, "turn"), 1, GL.GL_FALSE, turn)
        GL.glUniform2fv(GL.glGetUniformLocation(prog, "shift"), 2, [0.0, 0.0, 0.1, -0.05])
        GL.glUniform1i(GL.glGetUniformLocation(prog, "pick"), 2)
        GL.glVertexAttrib4Nub(3, 255, 128, 64, 255)
        GL.glVertexAttrib3f(5, 0.1, 0.0, 0.0)
        GL.glBegin(GL.GL_TRIANGLES)
        GL.glVertexAttrib2f(0, -0.8, -0.8)
        GL.glVertexAttrib2f(0, 0.8, -0.7)
        GL.glVertexAttrib2fv(0, (0.0, 0.8))
        GL.glEnd()
        GL.glVertexAttrib4fv(3, np.array([0.2, 0.9, 0.4, 1.0]))
        GL.glVertexAttrib3d(5, -0.3, 0.2, 0.0)
        GL.glUniform1i(GL.glGetUniformLocation(prog, "pick"), 1)
        GL.glBegin(GL.GL_TRIANGLES)
        GL.glVertex2f(-0.5, 0.0)
        GL.glVertex2f(0.2, 0.1)
        GL.glVertex2f(-0.1, 0.6)
        GL.glEnd()
    check(scene, 48, 48, **EXACT)


# -- ARB_shader_objects and OpenGL.GL.shaders ----------------------------------------------
def _arb_api(GL, GLU):
    out, call = _recorder(GL)
    vs = call(GL.glCreateShaderObjectARB, GL.GL_VERTEX_SHADER)
    call(GL.glShaderSourceARB, vs, VS)
    call(GL.glCompileShaderARB, vs)
    call(GL.glGetObjectParameterivARB, vs, GL.GL_OBJECT_COMPILE_STATUS_ARB)
    call(GL.glGetObjectParameterivARB, vs, GL.GL_OBJECT_TYPE_ARB)
    fs = call(GL.glCreateShaderObjectARB, GL.GL_FRAGMENT_SHADER)
    call(GL.glShaderSourceARB, fs, BAD_FS)
    call(GL.glCompileShaderARB, fs)
    call(GL.glGetInfoLogARB, fs, log=True)
    call(GL.glShaderSourceARB, fs, FS)
    call(GL.glCompileShaderARB, fs)
    prog = call(GL.glCreateProgramObjectARB)
    call(GL.glAttachObjectARB, prog, vs)
    call(GL.glAttachObjectARB, prog, fs)
    call(GL.glLinkProgramARB, prog)
    call(GL.glGetObjectParameterivARB, prog, GL.GL_OBJECT_LINK_STATUS_ARB)
    call(GL.glGetObjectParameterivARB, prog, GL.GL_OBJECT_TYPE_ARB)
    call(GL.glGetInfoLogARB, prog, log=True)
    call(GL.glUseProgramObjectARB, prog)
    tint = call(GL.glGetUniformLocationARB, prog, "tint")
    call(GL.glUniform4fARB, tint, 1.0, 0.5, 0.25, 1.0)
    call(GL.glUniform1fARB, tint, 1.0)
    call(GL.glUseProgramObjectARB, 0)
    return out


def test_arb_shader_objects(backend):
    from OpenGL.GL.ARB import shader_objects  # noqa: F401  (PyOpenGL's ARB names)

    def mesa(GL, GLU):
        from OpenGL.GL.ARB import shader_objects as arb
        import types
        ns = types.SimpleNamespace(**{n: getattr(GL, n) for n in dir(GL)})
        ns.__dict__.update({n: getattr(arb, n) for n in dir(arb) if n.startswith(("gl", "GL"))})
        return _arb_api(ns, GLU)
    expected = testing.run_mesa(mesa)
    actual = testing.run_fixedfunc(_arb_api, backend)
    assert expected == actual


def _helpers(shaders, GL):
    out = []
    try:
        shaders.compileShader(BAD_FS, GL.GL_FRAGMENT_SHADER)
    except shaders.ShaderCompilationError as exc:
        out.append(("compile", exc.args[0], exc.args[1], int(exc.args[2])))
    vs = shaders.compileShader(LINK_VS, GL.GL_VERTEX_SHADER)
    fs = shaders.compileShader([LINK_FS], GL.GL_FRAGMENT_SHADER)
    try:
        shaders.compileProgram(vs, fs)
    except shaders.ShaderLinkError as exc:
        out.append(("link", type(exc).__name__, exc.args[0].startswith("Link failure (0): b")))
    fs = shaders.compileShader(COLOR_FS.encode(), GL.GL_FRAGMENT_SHADER)
    prog = shaders.compileProgram(vs, fs)
    out.append(("program", type(prog).__name__, int(prog), prog.validated,
                int(GL.glGetShaderiv(vs, GL.GL_DELETE_STATUS))))
    with prog:
        out.append(("current", int(GL.glGetIntegerv(GL.GL_CURRENT_PROGRAM))))
    out.append(("after", int(GL.glGetIntegerv(GL.GL_CURRENT_PROGRAM))))
    return out


def test_shaders_helpers(backend):
    """compileShader / compileProgram as PyOpenGL 4.0.0's, from
    fixedfunc.gl.shaders (what OpenGL.GL.shaders is under fixedfunc run)."""
    from OpenGL.GL import shaders as theirs
    from fixedfunc.gl import shaders as ours
    import fixedfunc.gl.shaders as same
    assert same is ours
    expected = testing.run_mesa(lambda GL, GLU: _helpers(theirs, GL))
    actual = testing.run_fixedfunc(lambda GL, GLU: _helpers(ours, GL), backend)
    assert expected == actual
    assert expected[0][0] == "compile" and expected[1][0] == "link"


def test_run_maps_opengl_gl_shaders():
    from fixedfunc import run, glsl
    mod = run.build_module("OpenGL.GL.shaders")
    for name in glsl.SHADERS_HELPERS + ("glCreateShader", "glUseProgram", "GL_VERTEX_SHADER"):
        assert name in mod.__dict__, name
    assert mod.compileProgram is glsl.compileProgram


def test_run_maps_arb_shader_objects():
    from fixedfunc import run
    from fixedfunc import gl
    mod = run.build_module("OpenGL.GL.ARB.shader_objects")
    assert mod.glCreateShaderObjectARB is gl.glCreateShaderObjectARB
    assert mod.GL_OBJECT_COMPILE_STATUS_ARB == 0x8B81


# -- generic attribute arrays (glVertexAttribPointer) ------------------------------------
def _arb(GL, name):
    """An ARB_vertex_shader name: PyOpenGL keeps them in OpenGL.GL.ARB.vertex_shader;
    fixedfunc.gl has them as attributes outside its star import."""
    if GL.__name__ == "OpenGL.GL":
        from OpenGL.GL.ARB import vertex_shader
        return getattr(vertex_shader, name)
    return getattr(GL, name)


def _generic_array_api(GL, GLU):
    out, call = _recorder(GL)
    data = np.arange(12, dtype=np.float32)
    call(GL.glVertexAttribPointer, 3, 3, GL.GL_FLOAT, GL.GL_FALSE, 0, data)
    call(GL.glVertexAttribPointer, 2, 2, GL.GL_SHORT, GL.GL_TRUE, 8, [1, 2, 3, 4])
    call(_arb(GL, "glVertexAttribPointerARB"), 5, GL.GL_BGRA, GL.GL_UNSIGNED_BYTE, GL.GL_TRUE, 0,
         (GL.GLubyte * 8)(*range(8)))
    call(GL.glEnableVertexAttribArray, 3)
    call(_arb(GL, "glEnableVertexAttribArrayARB"), 5)
    call(GL.glVertexAttrib4f, 2, 2.7, -1.5, 0.5, -0.5)
    pnames = (GL.GL_VERTEX_ATTRIB_ARRAY_ENABLED, GL.GL_VERTEX_ATTRIB_ARRAY_SIZE,
              GL.GL_VERTEX_ATTRIB_ARRAY_TYPE, GL.GL_VERTEX_ATTRIB_ARRAY_STRIDE,
              GL.GL_VERTEX_ATTRIB_ARRAY_NORMALIZED, GL.GL_CURRENT_VERTEX_ATTRIB,
              0x88FD, 0x889F,  # _INTEGER, _BUFFER_BINDING
              0x88FE, 0x82D4, 0x82D5)  # _DIVISOR, GL_VERTEX_ATTRIB_BINDING, _RELATIVE_OFFSET
    for index in (0, 2, 3, 5, 9):
        for pname in pnames:
            call(GL.glGetVertexAttribiv, index, pname)
            call(GL.glGetVertexAttribfv, index, pname)
            call(_arb(GL, "glGetVertexAttribdvARB"), index, pname)
    call(GL.glGetVertexAttribiv, 16, GL.GL_VERTEX_ATTRIB_ARRAY_SIZE)
    call(GL.glGetVertexAttribiv, 2, GL.GL_TEXTURE_2D)
    # The pointer: the caller's own array when it needs no conversion.
    out.append(int(GL.glGetVertexAttribPointerv(3, GL.GL_VERTEX_ATTRIB_ARRAY_POINTER))
               == data.ctypes.data)
    out.append(int(_arb(GL, "glGetVertexAttribPointervARB")(2, GL.GL_VERTEX_ATTRIB_ARRAY_POINTER)) != 0)
    call(GL.glGetVertexAttribPointerv, 7, GL.GL_VERTEX_ATTRIB_ARRAY_POINTER)
    call(GL.glGetVertexAttribPointerv, 2, GL.GL_TEXTURE_2D)
    call(GL.glGetVertexAttribPointerv, 16, GL.GL_VERTEX_ATTRIB_ARRAY_POINTER)
    # Mesa's errors, and nothing stored.  (A bad stride: Mesa 22.3 stores the
    # rest of the call all the same, as for glVertexPointer; fixedfunc does
    # not, see the README: index 6 is not queried.)
    for args in ((16, 3, GL.GL_FLOAT, GL.GL_FALSE, 0), (1, 5, GL.GL_FLOAT, GL.GL_FALSE, 0),
                 (1, 0, GL.GL_FLOAT, GL.GL_FALSE, 0), (6, 3, GL.GL_FLOAT, GL.GL_FALSE, -4),
                 (6, 3, GL.GL_FLOAT, GL.GL_FALSE, 4096), (1, 5, GL.GL_FLOAT, GL.GL_FALSE, -1),
                 (1, GL.GL_BGRA, GL.GL_UNSIGNED_BYTE, GL.GL_FALSE, 0),
                 (1, GL.GL_BGRA, GL.GL_FLOAT, GL.GL_TRUE, 0), (1, 3, GL.GL_TEXTURE_2D, 0, 0)):
        call(GL.glVertexAttribPointer, *args, data)
    call(GL.glGetVertexAttribiv, 1, GL.GL_VERTEX_ATTRIB_ARRAY_SIZE)
    call(GL.glGetVertexAttribiv, 1, GL.GL_VERTEX_ATTRIB_ARRAY_STRIDE)
    call(GL.glEnableVertexAttribArray, 16)
    call(GL.glDisableVertexAttribArray, 16)
    # glPushClientAttrib(GL_CLIENT_VERTEX_ARRAY_BIT) keeps them.
    GL.glPushClientAttrib(GL.GL_CLIENT_VERTEX_ARRAY_BIT)
    call(GL.glDisableVertexAttribArray, 3)
    call(GL.glVertexAttribPointer, 3, 2, GL.GL_INT, GL.GL_FALSE, 12, [1, 2, 3])
    call(GL.glGetVertexAttribiv, 3, GL.GL_VERTEX_ATTRIB_ARRAY_TYPE)
    GL.glPopClientAttrib()
    for pname in pnames[:5]:
        call(GL.glGetVertexAttribiv, 3, pname)
    call(GL.glEnableVertexAttribArray, 0)
    call(GL.glIsEnabled, GL.GL_VERTEX_ARRAY)  # (generic 0 is not the vertex array's enable)
    # Between glBegin and glEnd: GL_INVALID_OPERATION at glEnd, nothing done.
    GL.glBegin(GL.GL_POINTS)
    call(GL.glEnableVertexAttribArray, 1)
    call(GL.glVertexAttribPointer, 1, 3, GL.GL_FLOAT, GL.GL_FALSE, 0, data)
    call(GL.glEnd)
    call(GL.glGetVertexAttribiv, 1, GL.GL_VERTEX_ATTRIB_ARRAY_ENABLED)
    call(GL.glGetVertexAttribiv, 1, GL.GL_VERTEX_ATTRIB_ARRAY_SIZE)
    return out


def test_generic_array_api_matches_mesa(backend):
    """glVertexAttribPointer[ARB] and its queries: values, dtypes, errors."""
    expected = testing.run_mesa(_generic_array_api)
    assert testing.run_fixedfunc(_generic_array_api, backend) == expected
    assert [v for v in expected if isinstance(v, bool)] == [True, True]  # (the pointers)


ARRAY_VS = """attribute vec3 pos;
attribute vec4 col;
attribute vec2 shade;
void main() {
    gl_FrontColor = vec4(col.rgb * shade.x + vec3(0.0, 0.0, shade.y), col.a);
    gl_Position = gl_ModelViewProjectionMatrix * vec4(pos, 1.0);
}
"""
# (name, GL type, normalized, values for four vertices' col): each converted
# as Mesa converts it, on the GPU for a draw and on the CPU in a list.
_COLOR_FORMS = {
    "ubyte_norm": ("GL_UNSIGNED_BYTE", True, [[255, 0, 0, 255], [0, 200, 0, 255],
                                              [10, 20, 250, 255], [128, 128, 0, 255]]),
    "byte_norm": ("GL_BYTE", True, [[127, -20, 9, 127], [13, 104, 3, 127], [7, 72, 127, 127],
                                    [64, 77, -128, 127]]),
    "ushort_norm": ("GL_UNSIGNED_SHORT", True, [[65535, 0, 1000, 65535],
                                                [0, 40000, 0, 65535],
                                                [3000, 2000, 65535, 65535],
                                                [32768, 32768, 0, 65535]]),
    "short_norm": ("GL_SHORT", True, [[32767, -3, 0, 32767], [0, 20000, 11, 32767],
                                      [100, 4000, 32767, 32767], [16000, 16001, -32768, 32767]]),
    "uint_norm": ("GL_UNSIGNED_INT", True, [[4294967295, 0, 7, 4294967295],
                                            [0, 3000000000, 0, 4294967295],
                                            [100000000, 2, 4294967295, 4294967295],
                                            [2147483648, 2147483647, 0, 4294967295]]),
    "int_norm": ("GL_INT", True, [[2147483647, 0, -5, 2147483647],
                                  [0, 1500000000, 0, 2147483647],
                                  [60000000, 9, 2147483647, 2147483647],
                                  [1073741824, 1073741823, -2147483648, 2147483647]]),
    "ubyte": ("GL_UNSIGNED_BYTE", False, [[1, 0, 0, 1], [0, 1, 0, 1], [0, 0, 1, 1],
                                          [1, 1, 0, 1]]),
    "short": ("GL_SHORT", False, [[1, 0, 0, 1], [0, 1, -1, 1], [0, 0, 1, 1], [1, 1, 0, 1]]),
    "double": ("GL_DOUBLE", False, [[0.9, 0.1, 0.2, 1.0], [0.1, 0.7, 0.3, 1.0],
                                    [0.33, 0.2, 0.8, 1.0], [0.5, 0.5, 0.1, 1.0]]),
}


def _array_program(GL):
    prog = GL.glCreateProgram()
    for kind, text in ((GL.GL_VERTEX_SHADER, ARRAY_VS), (GL.GL_FRAGMENT_SHADER, COLOR_FS)):
        sh = GL.glCreateShader(kind)
        GL.glShaderSource(sh, text)
        GL.glCompileShader(sh)
        GL.glAttachShader(prog, sh)
    GL.glBindAttribLocation(prog, 0, "pos")
    GL.glBindAttribLocation(prog, 4, "col")
    GL.glBindAttribLocation(prog, 7, "shade")
    GL.glLinkProgram(prog)
    GL.glUseProgram(prog)
    return prog


_POSITIONS = np.array([[-0.9, -0.9, 0.0], [0.9, -0.8, 0.0], [0.1, 0.9, 0.0], [-0.6, 0.4, 0.0]],
                      np.float32)


@pytest.mark.parametrize("form", sorted(_COLOR_FORMS))
def test_generic_arrays_draw(check, form):
    """Generic arrays feeding a program's attributes in glDrawArrays,
    glDrawElements, glArrayElement and compiled into display lists, each
    type converted as Mesa converts it; generic array 0 is the vertex."""
    type_name, normalized, values = _COLOR_FORMS[form]

    def scene(GL, GLU):
        _array_program(GL)
        gl_type = getattr(GL, type_name)
        dtype = {GL.GL_UNSIGNED_BYTE: np.uint8, GL.GL_BYTE: np.int8, GL.GL_SHORT: np.int16,
                 GL.GL_UNSIGNED_SHORT: np.uint16, GL.GL_INT: np.int32,
                 GL.GL_UNSIGNED_INT: np.uint32, GL.GL_DOUBLE: np.float64}[gl_type]
        col = np.array(values, dtype)
        GL.glVertexAttribPointer(0, 3, GL.GL_FLOAT, GL.GL_FALSE, 0, _POSITIONS)
        GL.glVertexAttribPointer(4, 4, gl_type, normalized, 0, col)
        # shade as a list of shorts, two per vertex, in an interleaved stride
        GL.glVertexAttribPointer(7, 2, GL.GL_SHORT, GL.GL_FALSE, 6,
                                 [1, 0, 9, 1, 0, 9, 1, 1, 9, 1, 0, 9])
        for index in (0, 4, 7):
            GL.glEnableVertexAttribArray(index)
        # The vertex array, enabled too, loses to generic array 0.
        GL.glVertexPointer(2, GL.GL_FLOAT, 0, [5.0] * 8)
        GL.glEnableClientState(GL.GL_VERTEX_ARRAY)
        GL.glDrawArrays(GL.GL_TRIANGLES, 0, 3)
        GL.glTranslatef(0.05, 0.05, 0.0)
        GL.glDrawElements(GL.GL_TRIANGLES, 3, GL.GL_UNSIGNED_BYTE, [3, 1, 2])
        lst = GL.glGenLists(2)
        GL.glNewList(lst, GL.GL_COMPILE)
        GL.glDrawArrays(GL.GL_TRIANGLE_FAN, 0, 4)
        GL.glEndList()
        GL.glNewList(lst + 1, GL.GL_COMPILE_AND_EXECUTE)
        GL.glBegin(GL.GL_TRIANGLES)
        for i in (0, 3, 2):
            GL.glArrayElement(i)
        GL.glEnd()
        GL.glEndList()
        GL.glScalef(0.5, 0.5, 1.0)
        GL.glCallList(lst)
        GL.glTranslatef(-0.8, 0.6, 0.0)
        GL.glCallList(lst + 1)
        GL.glTranslatef(1.2, 0.0, 0.0)
        GL.glBegin(GL.GL_TRIANGLES)
        for i in (1, 2, 3):
            GL.glArrayElement(i)
        GL.glEnd()
    check(scene, 48, 48, **EXACT)


def test_generic_array_zero_without_program(check):
    """Without a program, generic array 0 still feeds the vertex position
    (Mesa's ATTRIBUTE_MAP_MODE_GENERIC0), over the vertex array; a draw
    with neither draws nothing."""
    def scene(GL, GLU):
        GL.glColorPointer(3, GL.GL_FLOAT, 0, [1, 0, 0, 0, 1, 0, 0, 0, 1, 1, 1, 1])
        GL.glEnableClientState(GL.GL_COLOR_ARRAY)
        GL.glVertexAttribPointer(0, 3, GL.GL_FLOAT, GL.GL_FALSE, 0, _POSITIONS)
        GL.glDrawArrays(GL.GL_TRIANGLES, 0, 3)  # nothing: no vertex array, no generic 0
        GL.glEnableVertexAttribArray(0)
        GL.glDrawArrays(GL.GL_TRIANGLES, 1, 3)
        GL.glVertexPointer(2, GL.GL_FLOAT, 0, [0.0] * 8)
        GL.glEnableClientState(GL.GL_VERTEX_ARRAY)
        GL.glScalef(0.5, 0.5, 1.0)
        GL.glDrawArrays(GL.GL_TRIANGLES, 0, 3)
    check(scene, 32, 32, **EXACT)


def test_vertex_attrib_per_vertex(check):
    """glVertexAttrib between glBegin and glEnd: one value per vertex, in
    immediate mode (several primitives in one batch) and in display lists."""
    def scene(GL, GLU):
        _array_program(GL)
        GL.glVertexAttrib2f(7, 1.0, 0.0)
        GL.glVertexAttrib4f(4, 0.2, 0.2, 0.2, 1.0)
        GL.glBegin(GL.GL_TRIANGLES)  # col current for all three
        GL.glVertex3f(-0.9, 0.9, 0.0)
        GL.glVertex3f(-0.5, 0.9, 0.0)
        GL.glVertex3f(-0.7, 0.5, 0.0)
        GL.glEnd()
        GL.glBegin(GL.GL_TRIANGLES)  # per vertex (the batch's first primitive keeps 0.2)
        GL.glVertexAttrib4f(4, 1.0, 0.0, 0.0, 1.0)
        GL.glVertexAttrib3f(0, -0.8, -0.8, 0.0)
        GL.glVertexAttrib4Nub(4, 0, 255, 0, 255)
        GL.glVertexAttrib2f(7, 0.5, 0.5)
        GL.glVertex3f(0.8, -0.7, 0.0)
        GL.glVertexAttrib4fv(4, [0.0, 0.0, 1.0, 1.0])
        GL.glVertexAttrib3fv(0, (0.0, 0.8, 0.0))
        GL.glEnd()
        GL.glBegin(GL.GL_POINTS)  # the last values are current after glEnd
        GL.glVertex3f(0.7, 0.7, 0.0)
        GL.glEnd()
        lst = GL.glGenLists(1)
        GL.glNewList(lst, GL.GL_COMPILE)
        GL.glBegin(GL.GL_TRIANGLE_STRIP)
        for i, (x, y) in enumerate(((0.3, 0.3), (0.9, 0.3), (0.3, 0.9), (0.9, 0.9))):
            GL.glVertexAttrib4f(4, i / 3.0, 1.0 - i / 3.0, 0.5, 1.0)
            GL.glVertexAttrib2f(0, x, y)
        GL.glEnd()
        GL.glEndList()
        GL.glVertexAttrib4f(4, 0.0, 0.0, 0.0, 1.0)
        GL.glTranslatef(-1.1, -0.2, 0.0)
        GL.glCallList(lst)
        GL.glBegin(GL.GL_POINTS)  # (the list's last value is current now)
        GL.glVertex3f(0.9, -0.2, 0.0)
        GL.glEnd()
    check(scene, 48, 48, **EXACT)


# -- GL_COLOR_MATERIAL and the material uniforms ------------------------------------------
# Mesa's gl_FrontMaterial and light products read ctx->Light.Material, which
# color material fills from the current color only when vbo_exec copies its
# attributes to the current values (a flush of stored vertices, glBegin's
# heuristic flush, an array or list draw, glEnable/glColorMaterial): a glColor
# between primitives with no flush between reaches the material late.
_CM_FS = """void main() {
    gl_FragColor = vec4(gl_FrontMaterial.diffuse.r, gl_FrontLightProduct[0].ambient.g,
                        gl_FrontLightModelProduct.sceneColor.b, gl_BackMaterial.ambient.r);
}
"""
_CM_COLORS = ((0.9, 0.2, 0.4), (0.3, 0.6, 0.8), (0.1, 0.7, 0.5), (0.2, 0.4, 0.6),
              (0.8, 0.5, 0.3), (0.6, 0.6, 0.1))


def _cm_strip(GL, i, colors=None):
    """Strip ``i`` of six, bottom up, one quad; ``colors``: one per vertex."""
    y0 = -1 + i / 3
    GL.glBegin(GL.GL_QUADS)
    for k, (x, y) in enumerate(((-1, y0), (1, y0), (1, y0 + 1 / 3), (-1, y0 + 1 / 3))):
        if colors:
            GL.glColor3f(*colors[k])
        GL.glVertex2f(x, y)
    GL.glEnd()


def _cm_immediate(GL):
    GL.glEnable(GL.GL_COLOR_MATERIAL)
    GL.glUseProgram(_program(GL, _PLAIN_VS, _CM_FS))
    GL.glColor3f(*_CM_COLORS[0])
    _cm_strip(GL, 0)  # glBegin's heuristic flush copies the color in
    GL.glColor3f(*_CM_COLORS[1])
    _cm_strip(GL, 1)  # no flush: still the first color
    GL.glColor3f(*_CM_COLORS[2])
    GL.glEnable(GL.GL_DEPTH_TEST)  # a flush: the color is copied
    _cm_strip(GL, 2)
    _cm_strip(GL, 3, [_CM_COLORS[3]] * 3 + [_CM_COLORS[4]])  # colors inside: late
    GL.glColorMaterial(GL.GL_FRONT_AND_BACK, GL.GL_AMBIENT)  # copies the last vertex's
    _cm_strip(GL, 4)
    GL.glColor3f(*_CM_COLORS[5])
    _cm_strip(GL, 5)


def _cm_lists(GL):
    first = GL.glGenLists(6)
    for i in range(6):
        GL.glNewList(first + i, GL.GL_COMPILE)
        _cm_strip(GL, i)
        GL.glEndList()
    GL.glColorMaterial(GL.GL_FRONT, GL.GL_AMBIENT_AND_DIFFUSE)
    GL.glEnable(GL.GL_COLOR_MATERIAL)
    GL.glUseProgram(_program(GL, _PLAIN_VS, _CM_FS))
    for i, color in enumerate(_CM_COLORS):
        GL.glColor3f(*color)  # a list's vertices are drawn after a copy (FLUSH_FOR_DRAW)
        GL.glCallList(first + i)


def _cm_arrays(GL):
    GL.glColorMaterial(GL.GL_BACK, GL.GL_AMBIENT_AND_DIFFUSE)
    GL.glEnable(GL.GL_COLOR_MATERIAL)
    GL.glUseProgram(_program(GL, _PLAIN_VS, _CM_FS))
    GL.glEnableClientState(GL.GL_VERTEX_ARRAY)
    for i, color in enumerate(_CM_COLORS):
        y0 = -1 + i / 3
        GL.glVertexPointer(2, GL.GL_FLOAT, 0, np.array(
            [(-1, y0), (1, y0), (1, y0 + 1 / 3), (-1, y0 + 1 / 3)], np.float32))
        GL.glColor3f(*color)
        if i == 3:
            GL.glColorMaterial(GL.GL_FRONT, GL.GL_DIFFUSE)
        GL.glDrawArrays(GL.GL_QUADS, 0, 4)


@pytest.mark.parametrize("draw", [_cm_immediate, _cm_lists, _cm_arrays],
                         ids=["immediate", "lists", "arrays"])
def test_color_material_reaches_the_material_uniforms(check, draw):
    def scene(GL, GLU):
        GL.glLightfv(GL.GL_LIGHT0, GL.GL_AMBIENT, (0.5, 0.75, 0.25, 1.0))
        GL.glLightModelfv(GL.GL_LIGHT_MODEL_AMBIENT, (0.3, 0.2, 0.4, 1.0))
        draw(GL)
    expected, actual = check(scene, 8, 24, **EXACT)
    strips = {tuple(expected[r, 4]) for r in range(2, 24, 4)}
    assert len(strips) >= 3  # (the strips' materials differ)


# -- several shader objects per stage -----------------------------------------------------
# GL links the shaders of a stage together; exactly one has main.  Each
# declares the uniforms and varyings it uses (here both vertex shaders
# declare `tint` and `shade`, and call each other's functions).
MULTI_VS_MAIN = """varying vec4 shade;
uniform vec4 tint;
vec4 place(vec4 v);
vec4 lit();
void main() {
    shade = lit();
    gl_FrontColor = gl_Color.bgra;
    gl_Position = place(gl_Vertex);
}
"""
MULTI_VS_HELP = """uniform vec4 tint;  // the same uniform as the main shader's
varying vec4 shade;
vec4 place(vec4 v) { return gl_ModelViewProjectionMatrix * v; }
vec4 lit() { return gl_Color * tint; }
"""
MULTI_FS_MAIN = """varying vec4 shade;
vec4 mixed(vec4 a);
void main() { gl_FragColor = mixed(shade); }
"""
MULTI_FS_HELP = """uniform float amount;
vec4 mixed(vec4 a) { return mix(a, gl_Color, amount); }
"""


def _multi_program(GL, sources):
    prog = GL.glCreateProgram()
    for kind, text in sources:
        sh = GL.glCreateShader(kind)
        GL.glShaderSource(sh, text)
        GL.glCompileShader(sh)
        assert GL.glGetShaderiv(sh, GL.GL_COMPILE_STATUS), GL.glGetShaderInfoLog(sh)
        GL.glAttachShader(prog, sh)
    GL.glLinkProgram(prog)
    assert GL.glGetProgramiv(prog, GL.GL_LINK_STATUS), GL.glGetProgramInfoLog(prog)
    return prog


def test_several_shaders_per_stage(check):
    def scene(GL, GLU):
        GL.glEnable(GL.GL_DEPTH_TEST)
        _perspective(GL, GLU)
        vs, fs = GL.GL_VERTEX_SHADER, GL.GL_FRAGMENT_SHADER
        prog = _multi_program(GL, [(vs, MULTI_VS_HELP), (fs, MULTI_FS_HELP),
                                   (vs, MULTI_VS_MAIN), (fs, MULTI_FS_MAIN)])
        GL.glUseProgram(prog)
        GL.glUniform4f(GL.glGetUniformLocation(prog, "tint"), 0.9, 0.5, 0.2, 1.0)
        GL.glUniform1f(GL.glGetUniformLocation(prog, "amount"), 0.375)
        _quad_grid(GL, 6)
    expected, _ = check(scene, 48, 48, **EXACT)
    assert len({tuple(p) for p in expected.reshape(-1, 4)}) > 20


def _multi_link(sources):
    def run(GL, GLU):
        prog = GL.glCreateProgram()
        for kind, text in sources:
            sh = GL.glCreateShader(kind(GL))
            GL.glShaderSource(sh, text)
            GL.glCompileShader(sh)
            GL.glAttachShader(prog, sh)
        GL.glLinkProgram(prog)
        status = int(GL.glGetProgramiv(prog, GL.GL_LINK_STATUS))
        count = int(GL.glGetProgramiv(prog, GL.GL_ATTACHED_SHADERS))
        return status, bool(GL.glGetProgramInfoLog(prog)), count
    return run


_HELPER_DEF = "vec4 place(vec4 v) { return v; }\nvec4 lit() { return vec4(1.0); }\n"


@pytest.mark.parametrize("sources, linked", [
    ([(_vertex, MULTI_VS_MAIN), (_vertex, MULTI_VS_MAIN), (_fragment, LINK_FS)], False),
    ([(_vertex, MULTI_VS_HELP), (_vertex, NO_MAIN), (_fragment, MULTI_FS_MAIN),
      (_fragment, MULTI_FS_HELP)], False),
    ([(_vertex, MULTI_VS_MAIN), (_vertex, MULTI_VS_HELP), (_fragment, MULTI_FS_HELP),
      (_fragment, NO_MAIN)], False),
    ([(_vertex, MULTI_VS_MAIN), (_fragment, MULTI_FS_MAIN), (_fragment, MULTI_FS_HELP)],
     False),  # place() and lit() are declared, never defined
    ([(_vertex, MULTI_VS_MAIN), (_vertex, MULTI_VS_HELP), (_vertex, _HELPER_DEF),
      (_fragment, MULTI_FS_MAIN), (_fragment, MULTI_FS_HELP)], False),  # defined twice
    ([(_vertex, MULTI_VS_MAIN), (_vertex, MULTI_VS_HELP), (_fragment, MULTI_FS_MAIN),
      (_fragment, MULTI_FS_HELP)], True),
    ([(_vertex, NO_MAIN), (_vertex, MULTI_VS_MAIN), (_vertex, _HELPER_DEF)], True),
], ids=["two-mains", "no-vertex-main", "no-fragment-main", "unresolved", "defined-twice",
        "linked", "vertex-only"])
def test_several_shaders_per_stage_link_status(backend, sources, linked):
    expected = testing.run_mesa(_multi_link(sources))
    assert expected[0] == linked and expected[1] == (not linked)
    assert testing.run_fixedfunc(_multi_link(sources), backend) == expected


# -- glPolygonMode with a user program ----------------------------------------------------
# The generated unfilled pass's geometry stage outlines the polygons; the
# user's varyings (a struct-free mix: vec3, an array, gl_TexCoord[]) go
# through it, and through its clipper where a polygon crosses the volume.
UNFILLED_VS = """varying vec3 N;
varying vec2 uv[2];
void main() {
    N = gl_Normal;
    uv[0] = gl_Vertex.xy;
    uv[1] = gl_Color.rg;
    gl_FrontColor = gl_Color;
    gl_TexCoord[0] = vec4(0.25, 0.5, 0.75, 1.0) * gl_Vertex.x;
    gl_Position = ftransform();
}
"""
UNFILLED_FS = """varying vec3 N;
varying vec2 uv[2];
void main() {
    gl_FragColor = vec4(abs(N.x) + uv[1].x * 0.5, uv[0].y * 0.5 + 0.5,
                        gl_TexCoord[0].z + gl_Color.b * 0.25, 1.0);
}
"""


_UNFILLED_CASES = [(m, v, st) for m in ("line", "point") for v, st in (
    ("plain", "both"), ("flat", "both"), ("clipped", "both"), ("culled", "both"),
    ("plain", "vertex"), ("clipped", "vertex"), ("plain", "fragment"), ("clipped", "fragment"),
    ("two-side", "vertex"))]
_TWO_SIDE_VS = """void main() {
    gl_FrontColor = gl_Color;
    gl_BackColor = vec4(1.0, 0.0, 1.0, 1.0) - gl_Color.gbra;
    gl_Position = ftransform();
}
"""


@pytest.mark.parametrize("mode, variant, stages", _UNFILLED_CASES,
                         ids=["-".join(c) for c in _UNFILLED_CASES])
def test_polygon_mode_with_a_program(check, mode, variant, stages):
    def scene(GL, GLU):
        _perspective(GL, GLU)
        if variant == "clipped":
            GL.glScalef(1.7, 1.7, 1.0)  # (the outer quads cross the viewport's sides)
        if variant == "flat":
            GL.glShadeModel(GL.GL_FLAT)
        if variant == "two-side":  # (seen from behind: the back colors)
            GL.glRotatef(150.0, 0.0, 1.0, 0.0)
            GL.glEnable(GL.GL_VERTEX_PROGRAM_TWO_SIDE)
        polygon = GL.GL_LINE if mode == "line" else GL.GL_POINT
        if variant == "culled":
            GL.glPolygonMode(GL.GL_FRONT, polygon)
            GL.glEnable(GL.GL_CULL_FACE)
            GL.glCullFace(GL.GL_FRONT)
            GL.glFrontFace(GL.GL_CW)
            GL.glPolygonMode(GL.GL_BACK, polygon)
        else:
            GL.glPolygonMode(GL.GL_FRONT_AND_BACK, polygon)
        if mode == "point":
            GL.glPointSize(2.0)
        vs = None if stages == "fragment" else _TWO_SIDE_VS if variant == "two-side" \
            else UNFILLED_VS
        fs = {"both": UNFILLED_FS, "vertex": None,
              "fragment": "void main() { gl_FragColor = gl_Color.bgra * 0.75 + 0.25; }"}[stages]
        GL.glUseProgram(_program(GL, vs, fs))
        _quad_grid(GL, 4)
    expected, _ = check(scene, 48, 48, **EXACT)
    lit = (expected[..., :3] > 0).any(axis=2).sum()
    assert 10 < lit < 48 * 48 // 3  # outlines or points, not filled quads


# -- gl_PointSize -------------------------------------------------------------------------
POINT_SIZE_VS = """attribute float size;
void main() {
    gl_FrontColor = gl_Color;
    gl_PointSize = size;
    gl_Position = ftransform();
}
"""
_POINT_SIZES = [0.3, 1.0, 1.5, 2.5, 2.6, 3.4, 4.0, 5.5, 7.0, 9.49, 12.0, -2.0, 6.2, 3.0, 8.0,
                0.5, 1.49, 2.51, 10.5, 11.5]


@pytest.mark.parametrize("sizes", ["various", "largest"])
@pytest.mark.parametrize("enabled", [False, True])
def test_program_point_size(check, enabled, sizes):
    """With GL_VERTEX_PROGRAM_POINT_SIZE, points take gl_PointSize (rounded
    and clamped as a legacy point's size); without it, glPointSize.  Then
    the fixed-function points take glPointSize again."""
    values = _POINT_SIZES if sizes == "various" else [300.0, 3.0, 1.0]

    def scene(GL, GLU):
        GL.glPointSize(3.0)
        if enabled:
            GL.glEnable(GL.GL_VERTEX_PROGRAM_POINT_SIZE)
        prog = _program(GL, POINT_SIZE_VS, None)
        GL.glUseProgram(prog)
        loc = GL.glGetAttribLocation(prog, "size")
        GL.glBegin(GL.GL_POINTS)
        for k, size in enumerate(values):
            GL.glVertexAttrib1f(loc, size)
            GL.glColor3f(0.2 + 0.04 * k, 1.0 - 0.04 * k, 0.5)
            GL.glVertex2f(-0.8 + 0.4 * (k % 5) + 0.013 * k, -0.8 + 0.4 * (k // 5) + 0.007 * k)
        GL.glEnd()
        GL.glUseProgram(0)
        GL.glColor3f(1.0, 1.0, 1.0)
        GL.glBegin(GL.GL_POINTS)
        GL.glVertex2f(0.9, 0.9)
        GL.glVertex2f(0.75, 0.9)
        GL.glEnd()
    expected, _ = check(scene, 64, 64, **EXACT)
    assert len({tuple(p) for p in expected.reshape(-1, 4)}) > 3


_POINT_VS = """#version 120
void main() { gl_Position = ftransform(); gl_FrontColor = gl_Color; }"""
_POINT_FS = """#version 120
void main() { gl_FragColor = gl_Color.bgra; }"""


@pytest.mark.parametrize("stages", ["both", "vertex", "fragment"])
@pytest.mark.parametrize("primitive", ["points", "polygon_points"])
def test_program_points_stop_at_the_scissor_box(check, stages, primitive):
    """A program's GL 1.x points stop at the scissor box's bottom edge as
    Mesa's legacy points do (their sprites would pass one row below it:
    rasterization._point_scissor)."""
    def scene(GL, GLU):
        GL.glUseProgram(_program(GL, vs=_POINT_VS if stages != "fragment" else None,
                                 fs=_POINT_FS if stages != "vertex" else None))
        GL.glEnable(GL.GL_SCISSOR_TEST)
        GL.glScissor(10, 20, 30, 12)
        GL.glPointSize(3.0)
        GL.glColor3f(1.0, 0.5, 0.2)
        geometry.points_around_scissor_rows(GL, polygons=primitive == "polygon_points")
    check(scene)
