"""Batches across glBindTexture (renderer.texture_rebound): objects that each
bind one of a few textures on unit 0, NeHe style, are drawn in one batch,
each primitive sampling its slot's texture, and look like Mesa's, which
draws them one by one.  Against Mesa's compatibility profile."""
import numpy as np
import pytest

from fixedfunc import testing

RNG = np.random.default_rng(8)
IMAGES = [RNG.integers(0, 256, (8, 8, 3), dtype=np.uint8) for _ in range(12)]
LUMINANCE = RNG.integers(0, 256, (8, 8), dtype=np.uint8)


def _textures(GL, count=3, filters=("GL_LINEAR", "GL_NEAREST", "GL_LINEAR_MIPMAP_LINEAR")):
    names = GL.glGenTextures(count)
    for k, name in enumerate(names):
        GL.glBindTexture(GL.GL_TEXTURE_2D, name)
        GL.glTexParameteri(GL.GL_TEXTURE_2D, GL.GL_TEXTURE_MIN_FILTER,
                           getattr(GL, filters[k % len(filters)]))
        GL.glTexParameteri(GL.GL_TEXTURE_2D, GL.GL_GENERATE_MIPMAP, GL.GL_TRUE)
        GL.glTexImage2D(GL.GL_TEXTURE_2D, 0, GL.GL_RGB, 8, 8, 0, GL.GL_RGB,
                        GL.GL_UNSIGNED_BYTE, IMAGES[k])
    GL.glEnable(GL.GL_TEXTURE_2D)
    GL.glMatrixMode(GL.GL_PROJECTION)
    GL.glLoadIdentity()
    GL.glFrustum(-1, 1, -1, 1, 1, 10)
    GL.glMatrixMode(GL.GL_MODELVIEW)
    GL.glLoadIdentity()
    GL.glTranslatef(0, 0, -1.6)
    return [int(n) for n in names]


def _objects(GL, names, n=40, mode="GL_QUADS"):
    for k in range(n):
        GL.glBindTexture(GL.GL_TEXTURE_2D, names[k % len(names)])
        GL.glPushMatrix()
        GL.glTranslatef(-0.9 + 1.8 * (k % 8) / 8, -0.9 + 1.8 * (k // 8) / 5, 0.1 * (k % 3))
        GL.glRotatef(k * 23.0, 0.3, 0.4, 1.0)
        GL.glScalef(0.15, 0.15, 1.0)
        GL.glBegin(getattr(GL, mode))
        for s, t in ((0, 0), (1, 0), (1, 1), (0, 1)):
            GL.glColor3f(0.5 + 0.5 * s, 0.8, 0.5 + 0.5 * t)
            GL.glTexCoord2f(1.5 * s - 0.2, 1.3 * t)
            GL.glVertex2f(2 * s - 1, 2 * t - 1)
        GL.glEnd()
        GL.glPopMatrix()


@pytest.mark.parametrize("count", [3, 8, 11], ids=["three", "eight", "eleven"])
def test_objects_binding_textures(check, count):
    def scene(GL, GLU):
        _objects(GL, _textures(GL, count))
    expected, _ = check(scene, 96, 96)
    assert len(np.unique(expected.reshape(-1, 4), axis=0)) > 500


def test_the_objects_are_one_draw():
    """Three textures, forty objects: one batch, not forty."""
    def scene(GL, GLU):
        names = _textures(GL)
        from fixedfunc.context import current
        ctx = current()
        before = ctx.renderer.batches
        _objects(GL, names)
        GL.glFinish()
        return ctx.renderer.batches - before
    assert testing.run_fixedfunc(scene) == 1


def test_a_texture_of_another_format_draws_first(check):
    """Binding a texture whose base format changes the environment (RGB to
    LUMINANCE under GL_MODULATE: alpha from the texture or not) ends the
    batch; so does unit 1 and pending bitmaps.  (The bitmap is drawn
    untextured: after a draw with per-vertex coordinates Mesa textures a
    bitmap with its own texel coordinates, a Mesa bug, README.)"""
    def scene(GL, GLU):
        names = _textures(GL)
        lum = int(GL.glGenTextures(1))
        GL.glBindTexture(GL.GL_TEXTURE_2D, lum)
        GL.glTexParameteri(GL.GL_TEXTURE_2D, GL.GL_TEXTURE_MIN_FILTER, GL.GL_NEAREST)
        GL.glPixelStorei(GL.GL_UNPACK_ALIGNMENT, 1)
        GL.glTexImage2D(GL.GL_TEXTURE_2D, 0, GL.GL_LUMINANCE, 8, 8, 0, GL.GL_LUMINANCE,
                        GL.GL_UNSIGNED_BYTE, LUMINANCE)
        GL.glEnable(GL.GL_BLEND)
        GL.glBlendFunc(GL.GL_SRC_ALPHA, GL.GL_ONE_MINUS_SRC_ALPHA)
        GL.glColor4f(1.0, 1.0, 1.0, 0.6)
        _objects(GL, names + [lum], n=24)
        GL.glRasterPos2f(-0.9, 0.9)
        GL.glDisable(GL.GL_TEXTURE_2D)
        GL.glBitmap(8, 8, 0, 0, 9, 0, bytes([0xf0, 0, 0, 0] * 8))
        GL.glEnable(GL.GL_TEXTURE_2D)
        _objects(GL, names, n=8)
    check(scene, 96, 96)


def test_unfilled_lit_and_listed(check):
    """The slot goes through the unfilled pass's geometry stage, under
    lighting, and through display lists replaying glBindTexture."""
    def scene(GL, GLU):
        names = _textures(GL)
        GL.glEnable(GL.GL_LIGHTING)
        GL.glEnable(GL.GL_LIGHT0)
        GL.glEnable(GL.GL_COLOR_MATERIAL)
        GL.glPolygonMode(GL.GL_FRONT_AND_BACK, GL.GL_LINE)
        GL.glLineWidth(3.0)
        _objects(GL, names, n=16)
        GL.glPolygonMode(GL.GL_FRONT_AND_BACK, GL.GL_FILL)
        GL.glNewList(1, GL.GL_COMPILE)
        _objects(GL, names, n=12, mode="GL_POLYGON")
        GL.glEndList()
        GL.glTranslatef(0.05, 0.05, 0.0)
        GL.glCallList(1)
    expected, _ = check(scene, 96, 96)
    assert len(np.unique(expected.reshape(-1, 4), axis=0)) > 100


def test_a_bind_after_the_last_primitive(check):
    """Fuzz seed 3210: a glBindTexture after the batch's last glBegin, then
    nothing drawn: the batch still samples the texture its primitives were
    issued with."""
    def scene(GL, GLU):
        names = _textures(GL)
        _objects(GL, names[:1], n=6)
        GL.glBindTexture(GL.GL_TEXTURE_2D, names[1])
    expected, _ = check(scene, 64, 64)
    assert len(np.unique(expected.reshape(-1, 4), axis=0)) > 50
