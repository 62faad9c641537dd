"""glBitmap's fragments are textured (GL 2.1 section 3.7: they take the
raster position's associated data, its texture coordinates included), as
Mesa textures them: a GLUT bitmap string drawn with GL_TEXTURE_2D still on
comes out in the texel's color.  Against Mesa's compatibility profile."""
import numpy as np
import pytest

from fixedfunc import testing

IMAGE = np.random.default_rng(2).integers(0, 256, (4, 4, 4), dtype=np.uint8)
GLYPH = bytes([0xff, 0x0f, 0, 0] * 16)  # 16 x 16, 12 pixels a row (rows 4-byte aligned)


def _texture(GL, mag, env):
    GL.glBindTexture(GL.GL_TEXTURE_2D, 1)
    GL.glTexParameteri(GL.GL_TEXTURE_2D, GL.GL_TEXTURE_MIN_FILTER, GL.GL_NEAREST)
    GL.glTexParameteri(GL.GL_TEXTURE_2D, GL.GL_TEXTURE_MAG_FILTER, getattr(GL, mag))
    GL.glTexImage2D(GL.GL_TEXTURE_2D, 0, GL.GL_RGBA, 4, 4, 0, GL.GL_RGBA, GL.GL_UNSIGNED_BYTE,
                    IMAGE)
    GL.glTexEnvi(GL.GL_TEXTURE_ENV, GL.GL_TEXTURE_ENV_MODE, getattr(GL, env))
    GL.glEnable(GL.GL_TEXTURE_2D)


@pytest.mark.parametrize("mag,env", [("GL_LINEAR", "GL_MODULATE"), ("GL_NEAREST", "GL_MODULATE"),
                                     ("GL_LINEAR", "GL_DECAL"), ("GL_NEAREST", "GL_BLEND")])
def test_bitmaps_take_the_texture(check, mag, env):
    def scene(GL, GLU):
        _texture(GL, mag, env)
        GL.glTexEnvfv(GL.GL_TEXTURE_ENV, GL.GL_TEXTURE_ENV_COLOR, [0.2, 0.9, 0.4, 0.7])
        GL.glColor3f(0.8, 0.5, 1.0)
        GL.glTexCoord2f(0.3, 0.6)
        GL.glRasterPos2f(-0.5, -0.5)
        GL.glBitmap(16, 16, 0, 0, 18.0, 0.0, GLYPH)
        GL.glBitmap(16, 16, 0, 0, 0.0, 0.0, GLYPH)  # (moved along by the first's xmove)
    expected, _ = check(scene, 48, 48)
    colors = np.unique(expected.reshape(-1, 4), axis=0)
    assert len(colors) == 2 and tuple(colors[1][:3]) != (204, 127, 255)  # textured, not plain


def test_text_over_a_textured_quad(check):
    """A HUD line over a textured quad, texturing left on, a second unit
    modulating: the glyphs take the texels at the raster coordinates.  (The
    quad takes constant coordinates: after a draw whose coordinates are
    per vertex, Mesa's bitmap draw feeds unit 0 the bitmap's own texel
    coordinates, a Mesa bug, README.)"""
    def scene(GL, GLU):
        _texture(GL, "GL_LINEAR", "GL_MODULATE")
        GL.glActiveTexture(GL.GL_TEXTURE1)
        GL.glBindTexture(GL.GL_TEXTURE_2D, 1)
        GL.glEnable(GL.GL_TEXTURE_2D)
        GL.glActiveTexture(GL.GL_TEXTURE0)
        GL.glMultiTexCoord2f(GL.GL_TEXTURE0, 0.35, 0.55)
        GL.glMultiTexCoord2f(GL.GL_TEXTURE1, 0.6, 0.3)
        GL.glBegin(GL.GL_QUADS)
        for s, t in ((0, 0), (1, 0), (1, 1), (0, 1)):
            GL.glColor3f(0.4 + 0.6 * s, 0.9, 0.5 + 0.5 * t)
            GL.glVertex2f(1.6 * s - 0.8, 1.6 * t - 0.8)
        GL.glEnd()
        GL.glColor3f(1.0, 1.0, 0.6)
        GL.glMultiTexCoord2f(GL.GL_TEXTURE1, 0.7, 0.2)
        GL.glRasterPos2f(-0.9, 0.85)
        for _ in range(3):
            GL.glBitmap(16, 16, 0, 0, 17.0, 0.0, GLYPH)
    expected, _ = check(scene, 64, 64)
    assert len(np.unique(expected.reshape(-1, 4), axis=0)) > 50


def test_raster_coordinates_not_the_current_ones():
    """The spec's raster texture coordinates: a glTexCoord after glRasterPos
    does not change the bitmap's.  Mesa's bitmap cache draws with the
    current coordinates at its flush instead (a Mesa bug, README): so the
    Mesa frame with the coordinates set back before its flush is ours."""
    def ours(GL, GLU):
        _texture(GL, "GL_NEAREST", "GL_REPLACE")
        GL.glTexCoord2f(0.3, 0.6)
        GL.glRasterPos2f(-0.5, -0.5)
        GL.glTexCoord2f(0.9, 0.1)
        GL.glBitmap(16, 16, 0, 0, 0, 0, GLYPH)

    def mesa_as_the_spec(GL, GLU):
        _texture(GL, "GL_NEAREST", "GL_REPLACE")
        GL.glTexCoord2f(0.3, 0.6)
        GL.glRasterPos2f(-0.5, -0.5)
        GL.glBitmap(16, 16, 0, 0, 0, 0, GLYPH)

    actual = testing.render_fixedfunc(ours, 48, 48)
    testing.assert_images_match(testing.render_mesa(mesa_as_the_spec, 48, 48), actual,
                                "bitmap-raster-texcoords")
    assert (testing.render_mesa(ours, 48, 48) != actual).any()  # Mesa's bug shows


def test_raster_texture_coordinates_per_unit():
    """glRasterPos transforms each unit's coordinates by its texture matrix;
    GL_CURRENT_RASTER_TEXTURE_COORDS reads the active unit's."""
    def run(GL, GLU):
        GL.glMultiTexCoord4f(GL.GL_TEXTURE1, 0.1, 0.2, 0.3, 0.4)
        GL.glTexCoord2f(0.5, 0.6)
        GL.glActiveTexture(GL.GL_TEXTURE1)
        GL.glMatrixMode(GL.GL_TEXTURE)
        GL.glScalef(2, 3, 4)
        GL.glMatrixMode(GL.GL_MODELVIEW)
        GL.glRasterPos2f(0.1, 0.2)
        a = GL.glGetFloatv(GL.GL_CURRENT_RASTER_TEXTURE_COORDS).tolist()
        GL.glActiveTexture(GL.GL_TEXTURE0)
        return a, GL.glGetFloatv(GL.GL_CURRENT_RASTER_TEXTURE_COORDS).tolist()
    expected = testing.run_mesa(run)
    assert expected[0] != expected[1]
    assert testing.run_fixedfunc(run) == expected
