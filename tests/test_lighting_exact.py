"""Lit vertex colors bit for bit: fixedfunc's vertex stage against the
colors Mesa's own fixed-function vertex program computes.

Eight-bit pixels hide most last-bit differences in the lighting arithmetic
(a frame differs only where a color lands on a rounding tie, fuzz seed
90250 found one pixel), so this reads the float colors themselves: Mesa's
through feedback mode (GL_3D_COLOR, the colors its vertex program wrote),
fixedfunc's by transform feedback of the generated vertex program, run with
the uniforms the renderer uploaded for the same draw.

The scenes cover the two ways Mesa lights: in eye space, and in object
space, which it chooses when it needs no eye coordinates (directional
lights, no spot, no local viewer, no separate specular, and a
length-preserving modelview; light.c _mesa_update_tnl_spaces): the normal
is then used untransformed and the lights are brought to object space.
"""
import math

import moderngl
import numpy as np
import pytest

from fixedfunc import program, testing

rng = np.random.default_rng(90250)
NORMALS = [tuple(float(c) for c in n) for n in rng.normal(size=(40, 3)).astype(np.float32)]
POINTS = [tuple(float(c) for c in p) for p in rng.uniform(-0.5, 0.5, (40, 3)).astype(np.float32)]


def _rotations(gl):
    gl.glRotatef(-156.0, -0.17, -0.158, 0.488)
    gl.glTranslatef(0.29, -0.008, -0.08)
    gl.glRotated(-113.1, 0.739, -0.809, 0.405)


SCENES = {
    # Mesa lights these in object space.
    "directional, rotated": lambda gl: _rotations(gl),
    "directional, rotated, normalize": lambda gl: (gl.glEnable(gl.GL_NORMALIZE), _rotations(gl)),
    "directional, rotated, rescale": lambda gl: (gl.glEnable(gl.GL_RESCALE_NORMAL),
                                                 _rotations(gl)),
    "two directional lights, rotated": lambda gl: (
        gl.glEnable(gl.GL_LIGHT1),
        gl.glLightfv(gl.GL_LIGHT1, gl.GL_POSITION, (-0.3, 0.7, 0.4, 0.0)),
        gl.glLightfv(gl.GL_LIGHT1, gl.GL_DIFFUSE, (0.3, 0.9, 0.6, 1.0)),
        _rotations(gl)),
    # And these in eye space.
    "directional, scaled": lambda gl: (_rotations(gl), gl.glScalef(1.3, 0.8, 1.1)),
    "directional, scaled, normalize": lambda gl: (gl.glEnable(gl.GL_NORMALIZE), _rotations(gl),
                                                  gl.glScalef(1.3, 0.8, 1.1)),
    "local viewer": lambda gl: (gl.glLightModeli(gl.GL_LIGHT_MODEL_LOCAL_VIEWER, 1),
                                _rotations(gl)),
    "separate specular": lambda gl: (
        gl.glLightModeli(gl.GL_LIGHT_MODEL_COLOR_CONTROL, gl.GL_SEPARATE_SPECULAR_COLOR),
        _rotations(gl)),
    "positional, w = 2": lambda gl: (
        gl.glLightfv(gl.GL_LIGHT0, gl.GL_POSITION, (0.7, 1.3, 2.9, 2.0)), _rotations(gl)),
    "spot": lambda gl: (
        gl.glLightfv(gl.GL_LIGHT0, gl.GL_POSITION, (0.1, 0.2, 3.0, 1.0)),
        gl.glLightfv(gl.GL_LIGHT0, gl.GL_SPOT_DIRECTION, (0.05, -0.1, -1.0)),
        gl.glLightf(gl.GL_LIGHT0, gl.GL_SPOT_CUTOFF, 37.3),
        gl.glLightf(gl.GL_LIGHT0, gl.GL_SPOT_EXPONENT, 3.7),
        _rotations(gl)),
    "directional spot": lambda gl: (
        gl.glLightfv(gl.GL_LIGHT0, gl.GL_SPOT_DIRECTION, (0.3, -0.2, -1.0)),
        gl.glLightf(gl.GL_LIGHT0, gl.GL_SPOT_CUTOFF, 80.0),
        _rotations(gl)),
}


def _setup(gl, name):
    gl.glEnable(gl.GL_LIGHTING)
    gl.glEnable(gl.GL_LIGHT0)
    # Light and material values off any short binary fraction, so that the
    # sums round (a light set under the identity, then the scene's matrix).
    gl.glLightfv(gl.GL_LIGHT0, gl.GL_POSITION, (0.31, 0.47, 0.83, 0.0))
    gl.glLightfv(gl.GL_LIGHT0, gl.GL_AMBIENT, (0.488, 0.986, 0.797, 1.0))
    gl.glMaterialfv(gl.GL_FRONT, gl.GL_SPECULAR, (0.7, 0.6, 0.9, 1.0))
    gl.glMaterialf(gl.GL_FRONT, gl.GL_SHININESS, 23.0)
    SCENES[name](gl)


def _points(gl):
    gl.glBegin(gl.GL_POINTS)
    for n, p in zip(NORMALS, POINTS):
        gl.glNormal3f(*n)
        gl.glVertex3f(*p)
    gl.glEnd()


def _mesa_colors(name):
    def scene(gl, glu):
        _setup(gl, name)
        gl.glFeedbackBuffer(len(POINTS) * 8, gl.GL_3D_COLOR)
        gl.glRenderMode(gl.GL_FEEDBACK)
        _points(gl)
        items = gl.glRenderMode(gl.GL_RENDER)
        return [tuple(float(c) for c in item[1].color) for item in items]
    colors = testing.run_mesa(scene, 32, 32)
    assert len(colors) == len(POINTS)
    return np.array(colors, np.float32)


def _fixedfunc_colors(name, backend):
    out = {}

    def scene(gl, glu):
        _setup(gl, name)
        _points(gl)
        gl.glFinish()
        renderer = gl._ctx.renderer
        (key, prog), = [(k, p) for k, p in renderer.programs._programs.items()
                        if k.lighting is not None]
        out["key"] = key
        vs, _, _ = program.compose(key, renderer.programs.matrix_slots)
        mgl = gl._ctx._mgl
        tf = mgl.program(vertex_shader=vs, varyings=["FFVertex.color"])
        for uname, (u, _) in prog.uniforms.items():
            if uname in tf:  # (an array as long as each program keeps it)
                data, size = u.read(), len(tf[uname].read())
                tf[uname].write(data[:size] + bytes(max(size - len(data), 0)))
        pos = np.array([p + (1.0,) for p in POINTS], np.float32)
        nor = np.array(NORMALS, np.float32)
        content = [(mgl.buffer(pos.tobytes()), "4f", "a_position"),
                   (mgl.buffer(nor.tobytes()), "3f", "a_normal")]
        vao = mgl.vertex_array(tf, content, skip_errors=True)
        buf = mgl.buffer(reserve=len(POINTS) * 16)
        vao.transform(buf, moderngl.POINTS, vertices=len(POINTS))
        out["colors"] = np.frombuffer(buf.read(), np.float32).reshape(-1, 4).copy()
    testing.run_fixedfunc(scene, backend, 32, 32)
    return out["key"], out["colors"]


@pytest.mark.parametrize("name", list(SCENES))
def test_vertex_colors_bit_for_bit(backend, name):
    expected = _mesa_colors(name)
    key, actual = _fixedfunc_colors(name, backend)
    object_space = "rotated" in name
    assert key.lighting.object_space == object_space or "scaled" in name
    # Not a frame that cannot fail: the colors vary, and lighting is on.
    assert len({tuple(c) for c in expected[:, :3]}) >= 10
    bad = np.flatnonzero((expected[:, :3] != actual[:, :3]).any(axis=1))
    assert not len(bad), (
        f"{len(bad)} of {len(POINTS)} vertex colors differ, e.g. Mesa "
        f"{[c.hex() for c in map(float, expected[bad[0]])]} / fixedfunc "
        f"{[c.hex() for c in map(float, actual[bad[0]])]}")


def test_eye_space_lighting_would_differ(backend):
    """The object-space path is not a no-op: lit in eye space, the rotated
    scene's colors differ from Mesa's in the last bit somewhere."""
    name = "directional, rotated, normalize"
    expected = _mesa_colors(name)
    original = program.stage_defines

    def eye_space(key):
        if key.lighting is not None:
            key = key._replace(lighting=key.lighting._replace(object_space=0))
        return original(key)
    program.stage_defines = eye_space
    try:
        _, actual = _fixedfunc_colors(name, backend)
    finally:
        program.stage_defines = original
    assert (expected[:, :3] != actual[:, :3]).any()
    assert np.abs(expected[:, :3] - actual[:, :3]).max() < 1e-6 * math.sqrt(3)
