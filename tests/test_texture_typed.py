"""PyOpenGL's typed image functions (glTexImage2Dub, glTexSubImage2Df,
glGetTexImagef...: OpenGL/GL/images.py typedImageFunction): the sizes come
from the array's dimensions, width first, the type from the suffix; against
PyOpenGL on Mesa."""
import numpy as np
import pytest

from fixedfunc import testing

RNG = np.random.default_rng(11)


def _run(fn):
    expected = testing.run_mesa(fn)
    actual = testing.run_fixedfunc(fn)
    return expected, actual


def _shape(v):
    if isinstance(v, np.ndarray):
        return ("ndarray", str(v.dtype), v.shape, v.tolist())
    return (type(v).__name__, v)


@pytest.mark.parametrize("suffix,dtype", [("ub", np.uint8), ("f", np.float32), ("us", np.uint16),
                                          ("b", np.int8), ("i", np.int32)])
def test_typed_teximage_2d(suffix, dtype):
    if dtype == np.float32:
        data = RNG.random((4, 3, 4)).astype(dtype)
    else:
        info = np.iinfo(dtype)
        data = RNG.integers(max(info.min, -1000), min(info.max, 100000), (4, 3, 4)).astype(dtype)

    def fn(GL, GLU):
        GL.glPixelStorei(GL.GL_UNPACK_ALIGNMENT, 1)
        getattr(GL, "glTexImage2D" + suffix)(GL.GL_TEXTURE_2D, 0, GL.GL_RGBA, 0, GL.GL_RGBA,
                                              data)
        size = (int(GL.glGetTexLevelParameteriv(GL.GL_TEXTURE_2D, 0, GL.GL_TEXTURE_WIDTH)),
                int(GL.glGetTexLevelParameteriv(GL.GL_TEXTURE_2D, 0, GL.GL_TEXTURE_HEIGHT)))
        getattr(GL, "glTexSubImage2D" + suffix)(GL.GL_TEXTURE_2D, 0, 1, 1, GL.GL_RGBA,
                                                 data[:2, :2])
        return size, _shape(GL.glGetTexImagef(GL.GL_TEXTURE_2D, 0, GL.GL_RGBA)), \
            _shape(GL.glGetTexImageub(GL.GL_TEXTURE_2D, 0, GL.GL_RGBA))
    expected, actual = _run(fn)
    assert expected[0] == (4, 3)  # width from the array's first dimension
    assert actual == expected


def test_typed_teximage_1d_and_3d():
    line = RNG.integers(0, 256, (8, 3)).astype(np.uint8)
    volume = RNG.random((2, 4, 2, 1)).astype(np.float32)

    def fn(GL, GLU):
        GL.glPixelStorei(GL.GL_UNPACK_ALIGNMENT, 1)
        GL.glTexImage1Dub(GL.GL_TEXTURE_1D, 0, GL.GL_RGB, 0, GL.GL_RGB, line)
        GL.glTexImage3Df(GL.GL_TEXTURE_3D, 0, GL.GL_LUMINANCE, 0, GL.GL_LUMINANCE, volume)
        return (_shape(GL.glGetTexImageub(GL.GL_TEXTURE_1D, 0, GL.GL_RGB)),
                _shape(GL.glGetTexImagef(GL.GL_TEXTURE_3D, 0, GL.GL_LUMINANCE)),
                int(GL.glGetTexLevelParameteriv(GL.GL_TEXTURE_3D, 0, GL.GL_TEXTURE_DEPTH)))
    expected, actual = _run(fn)
    assert actual == expected
