"""GL 3.0's packed depth-stencil names that legacy code uses with the pixel
and texture calls: fixedfunc.gl exports them with PyOpenGL's values, and the
calls take them as Mesa 22.3 (through PyOpenGL) does: PyOpenGL's image
wrappers know no GL_UNSIGNED_INT_24_8 or FLOAT_32_UNSIGNED_INT_24_8_REV type
(its KeyError, on both sides); the depth-stencil internal formats store
GL_DEPTH_COMPONENT data, sampled and read back as depth, with 8 stencil
bits reported."""
import numpy as np
import pytest

from fixedfunc import gl as ffgl
from fixedfunc import testing

NAMES = ("GL_DEPTH_STENCIL", "GL_UNSIGNED_INT_24_8", "GL_DEPTH24_STENCIL8",
         "GL_DEPTH32F_STENCIL8", "GL_FLOAT_32_UNSIGNED_INT_24_8_REV", "GL_TEXTURE_STENCIL_SIZE")


def test_names_are_pyopengls():
    import OpenGL.GL as G
    for name in NAMES:
        assert int(getattr(ffgl, name)) == int(getattr(G, name)), name
        assert name in ffgl.__all__


def _err(gl, fn, *args):
    try:
        fn(*args)
        return int(gl.glGetError())
    except gl.GLError as exc:
        return int(exc.err)
    except (KeyError, ValueError) as exc:  # (PyOpenGL's wrappers, before GL)
        return type(exc).__name__


def test_depth_stencil_calls_as_mesa(backend):
    def fn(gl, glu):
        out = []
        DS, U248, D24S8, F32, D32FS8 = (gl.GL_DEPTH_STENCIL, gl.GL_UNSIGNED_INT_24_8,
                                        gl.GL_DEPTH24_STENCIL8,
                                        gl.GL_FLOAT_32_UNSIGNED_INT_24_8_REV,
                                        gl.GL_DEPTH32F_STENCIL8)
        words = np.arange(16, dtype=np.uint32) * 0x01234567
        depths = np.linspace(0.0, 1.0, 16, dtype=np.float32)
        gl.glBindTexture(gl.GL_TEXTURE_2D, 1)
        out.append(int(gl.glGetTexLevelParameteriv(gl.GL_TEXTURE_2D, 0,
                                                    gl.GL_TEXTURE_INTERNAL_FORMAT)))
        for internal in (DS, D24S8, D32FS8, gl.GL_DEPTH_COMPONENT, gl.GL_RGBA):
            for fmt, typ, data in ((DS, U248, words), (DS, F32, words),
                                   (gl.GL_DEPTH_COMPONENT, gl.GL_FLOAT, depths),
                                   (DS, gl.GL_FLOAT, depths), (gl.GL_RGBA, U248, words),
                                   (gl.GL_RGBA, gl.GL_UNSIGNED_BYTE, bytes(64))):
                e = _err(gl, gl.glTexImage2D, gl.GL_TEXTURE_2D, 0, internal, 4, 4, 0, fmt, typ,
                         data)
                out.append((internal, fmt, typ, e, [
                    int(gl.glGetTexLevelParameteriv(gl.GL_TEXTURE_2D, 0, p)) for p in (
                        gl.GL_TEXTURE_INTERNAL_FORMAT, gl.GL_TEXTURE_DEPTH_SIZE,
                        gl.GL_TEXTURE_STENCIL_SIZE, gl.GL_TEXTURE_RED_SIZE)]))
        gl.glTexImage2D(gl.GL_TEXTURE_2D, 0, D24S8, 4, 4, 0, gl.GL_DEPTH_COMPONENT, gl.GL_FLOAT,
                        depths)
        out.append(_err(gl, gl.glTexSubImage2D, gl.GL_TEXTURE_2D, 0, 1, 1, 2, 2,
                        gl.GL_DEPTH_COMPONENT, gl.GL_FLOAT, depths[:4][::-1].copy()))
        for fmt, typ in ((gl.GL_DEPTH_COMPONENT, gl.GL_FLOAT), (DS, U248),
                         (gl.GL_RGBA, gl.GL_UNSIGNED_BYTE), (DS, gl.GL_FLOAT)):
            buf = np.zeros(64, np.float32)
            out.append((fmt, typ, _err(gl, gl.glGetTexImage, gl.GL_TEXTURE_2D, 0, fmt, typ, buf),
                        buf[:16].tolist()))
        gl.glBindTexture(gl.GL_TEXTURE_3D, 2)
        out.append(_err(gl, gl.glTexImage3D, gl.GL_TEXTURE_3D, 0, D24S8, 2, 2, 2, 0,
                        gl.GL_DEPTH_COMPONENT, gl.GL_FLOAT, depths[:8]))
        for call in ((gl.glReadPixels, 0, 0, 2, 2, DS, U248),
                     (gl.glReadPixels, 0, 0, 2, 2, DS, gl.GL_FLOAT),
                     (gl.glDrawPixels, 2, 2, DS, U248, words[:4]),
                     (gl.glDrawPixels, 2, 2, DS, gl.GL_UNSIGNED_BYTE, words[:4]),
                     (gl.glCopyPixels, 0, 0, 2, 2, DS)):
            out.append(_err(gl, *call))
        return out
    expected = testing.run_mesa(fn)
    assert expected[0] == 0x1908 and any(row[3] == 0 for row in expected[1:31])
    assert testing.run_fixedfunc(fn, backend) == expected


def test_stencil_of_a_depth_stencil_texture_is_not_read_back():
    """Not provided (README): glGetTexImage(GL_STENCIL_INDEX) of a
    depth-stencil texture is GL_INVALID_OPERATION, as for a depth one; Mesa
    returns its stencil, undefined (only depth data reaches it through
    PyOpenGL, whose wrappers know no GL_UNSIGNED_INT_24_8)."""
    def fn(gl, glu):
        gl.glBindTexture(gl.GL_TEXTURE_2D, 1)
        gl.glTexImage2D(gl.GL_TEXTURE_2D, 0, gl.GL_DEPTH24_STENCIL8, 4, 4, 0,
                        gl.GL_DEPTH_COMPONENT, gl.GL_FLOAT, np.zeros(16, np.float32))
        buf = np.full(16, 9, np.uint8)
        return _err(gl, gl.glGetTexImage, gl.GL_TEXTURE_2D, 0, gl.GL_STENCIL_INDEX,
                    gl.GL_UNSIGNED_BYTE, buf), buf.tolist()
    assert testing.run_mesa(fn)[0] == 0
    assert testing.run_fixedfunc(fn) == (0x0502, [9] * 16)


@pytest.mark.parametrize("internal", ["GL_DEPTH_STENCIL", "GL_DEPTH24_STENCIL8",
                                      "GL_DEPTH32F_STENCIL8"])
def test_depth_stencil_texture_samples_its_depth(check, internal):
    depths = np.linspace(0.0, 1.0, 64, dtype=np.float32).reshape(8, 8) ** 2

    def scene(gl, glu):
        gl.glBindTexture(gl.GL_TEXTURE_2D, 1)
        gl.glTexParameteri(gl.GL_TEXTURE_2D, gl.GL_TEXTURE_MIN_FILTER, gl.GL_NEAREST)
        gl.glTexParameteri(gl.GL_TEXTURE_2D, gl.GL_TEXTURE_MAG_FILTER, gl.GL_NEAREST)
        gl.glTexImage2D(gl.GL_TEXTURE_2D, 0, getattr(gl, internal), 8, 8, 0,
                        gl.GL_DEPTH_COMPONENT, gl.GL_FLOAT, depths)
        gl.glEnable(gl.GL_TEXTURE_2D)
        for i, (mode, compare) in enumerate(((gl.GL_LUMINANCE, False), (gl.GL_ALPHA, False),
                                             (gl.GL_INTENSITY, True))):
            gl.glTexParameteri(gl.GL_TEXTURE_2D, gl.GL_DEPTH_TEXTURE_MODE, mode)
            gl.glTexParameteri(gl.GL_TEXTURE_2D, gl.GL_TEXTURE_COMPARE_MODE,
                               gl.GL_COMPARE_R_TO_TEXTURE if compare else gl.GL_NONE)
            gl.glColor4f(0.9, 0.6, 0.3, 1.0)
            gl.glBegin(gl.GL_QUADS)
            x0 = -1 + 2 * i / 3
            for s, t in ((0, 0), (1, 0), (1, 1), (0, 1)):
                gl.glTexCoord3f(s, t, 0.4)
                gl.glVertex2f(x0 + 0.6 * s, 2 * t - 1)
            gl.glEnd()
    expected, _ = check(scene, 48, 32, off_threshold=0, max_off_fraction=0.0)
    assert len(np.unique(expected.reshape(-1, 4), axis=0)) > 8
