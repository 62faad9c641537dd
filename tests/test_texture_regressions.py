"""Texturing cases the fuzzer found (fixedfunc/fuzz.py), against Mesa."""
import numpy as np


def test_clamp_on_a_coordinate_the_target_lacks(check):
    """Fuzz seed 220: GL_TEXTURE_WRAP_T = GL_CLAMP on a mipmapped 1D texture
    (T is no coordinate of it) sampled with a projective q: the lookup is
    the plain one (it took GL_CLAMP's path, 9 pixels off by 1)."""
    def scene(GL, GLU):
        data = np.array([105, 140, 9, 249, 94, 247, 163, 122, 20, 37, 186, 186, 73, 201, 198,
                         35, 167, 180, 5, 147], np.uint8)
        GL.glTexImage1D(GL.GL_TEXTURE_1D, 0, 2, 5, 0, GL.GL_RGBA, GL.GL_UNSIGNED_BYTE, data)
        GL.glTexImage1D(GL.GL_TEXTURE_1D, 1, 2, 2, 0, GL.GL_RGBA, GL.GL_UNSIGNED_BYTE,
                        np.array([26, 248, 132, 78, 213, 60, 5, 19], np.uint8))
        GL.glTexImage1D(GL.GL_TEXTURE_1D, 2, 2, 1, 0, GL.GL_RGBA, GL.GL_UNSIGNED_BYTE,
                        np.array([33, 199, 134, 233], np.uint8))
        GL.glTexParameterf(GL.GL_TEXTURE_1D, GL.GL_TEXTURE_WRAP_T, GL.GL_CLAMP)
        GL.glEnable(GL.GL_TEXTURE_1D)
        GL.glBegin(GL.GL_TRIANGLES)
        GL.glVertex3f(-0.707, -0.055, 0.009)
        GL.glVertex3f(0.372, -0.887, -0.441)
        GL.glTexCoord4f(0.367, 0.814, 0.0, 1.426)
        GL.glVertex3f(-0.056, -0.736, -0.353)
        GL.glEnd()
    expected, _ = check(scene, 48, 48)
    assert len(np.unique(expected.reshape(-1, 4), axis=0)) > 3
