"""Texture coordinates that are the current value, not per vertex, against
Mesa: its fixed-function fragment program then reads them as a constant
(ff_fragment_shader.cpp load_texture, gl_CurrentAttribFrag), unless texgen,
a texture matrix or the vertex format makes them varying
(filter_fp_input_mask).  At a texel boundary (0.25 * 8 = 2.0) an
interpolation of equal values under a perspective moves the boundary by an
ulp, so the frames tell the two apart."""
import numpy as np
import pytest

RNG = np.random.default_rng(4)
IMAGE = RNG.integers(0, 256, (8, 8, 4), dtype=np.uint8)


def _setup(GL):
    GL.glBindTexture(GL.GL_TEXTURE_2D, 1)
    GL.glTexParameteri(GL.GL_TEXTURE_2D, GL.GL_TEXTURE_MIN_FILTER, GL.GL_NEAREST)
    GL.glTexParameteri(GL.GL_TEXTURE_2D, GL.GL_TEXTURE_MAG_FILTER, GL.GL_NEAREST)
    GL.glTexImage2D(GL.GL_TEXTURE_2D, 0, GL.GL_RGBA, 8, 8, 0, GL.GL_RGBA, GL.GL_UNSIGNED_BYTE,
                    IMAGE)
    GL.glEnable(GL.GL_TEXTURE_2D)
    GL.glMatrixMode(GL.GL_PROJECTION)
    GL.glLoadIdentity()
    GL.glFrustum(-1, 1, -1, 1, 1, 10)
    GL.glMatrixMode(GL.GL_MODELVIEW)
    GL.glLoadIdentity()
    GL.glTranslatef(0, 0, -2)
    GL.glRotatef(60, 1, 0.3, 0)


def _fan():
    out = []
    for i in range(40):
        a = i * 0.7
        out += [(np.cos(a), np.sin(a), 0.3 * np.cos(3 * a)),
                (np.cos(a + 0.5), np.sin(a + 0.5), 0.0), (0.0, 0.0, 0.5)]
    return np.array(out, np.float32)


FAN = _fan()


def _draw(GL, how):
    if how == "arrays":
        GL.glEnableClientState(GL.GL_VERTEX_ARRAY)
        GL.glVertexPointer(3, GL.GL_FLOAT, 0, FAN)
        GL.glDrawArrays(GL.GL_TRIANGLES, 0, len(FAN))
        GL.glDisableClientState(GL.GL_VERTEX_ARRAY)
        return
    if how == "list":
        GL.glNewList(1, GL.GL_COMPILE)
    GL.glBegin(GL.GL_TRIANGLES)
    for v in FAN:
        GL.glVertex3f(*map(float, v))
    GL.glEnd()
    if how == "list":
        GL.glEndList()
        GL.glCallList(1)


@pytest.mark.parametrize("how", ["immediate", "arrays", "list"])
@pytest.mark.parametrize("varying", [None, "texgen", "matrix"])
def test_current_coordinates_at_a_texel_boundary(check, how, varying):
    def scene(GL, GLU):
        _setup(GL)
        if varying == "texgen":  # (a plane that gives 0.25 everywhere: still varying)
            GL.glTexGeni(GL.GL_S, GL.GL_TEXTURE_GEN_MODE, GL.GL_OBJECT_LINEAR)
            GL.glTexGenfv(GL.GL_S, GL.GL_OBJECT_PLANE, [0.0, 0.0, 0.0, 0.25])
            GL.glEnable(GL.GL_TEXTURE_GEN_S)
        elif varying == "matrix":
            GL.glMatrixMode(GL.GL_TEXTURE)
            GL.glTranslatef(0.0, 0.125, 0.0)
            GL.glMatrixMode(GL.GL_MODELVIEW)
        GL.glTexCoord2f(0.25, 0.75)
        _draw(GL, how)
    expected, _ = check(scene)
    assert len(np.unique(expected.reshape(-1, 4), axis=0)) > 1


def test_coordinates_set_inside_the_primitive_are_varying(check):
    def scene(GL, GLU):
        _setup(GL)
        GL.glBegin(GL.GL_TRIANGLES)
        GL.glTexCoord2f(0.25, 0.75)
        for v in FAN:
            GL.glVertex3f(*map(float, v))
        GL.glEnd()
    check(scene)
