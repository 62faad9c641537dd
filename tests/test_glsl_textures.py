"""GLSL programs that sample textures (GL 2.1 section 2.15.4) against Mesa's
compatibility profile: samplers set with glUniform1i read their unit's bound
texture of the sampler's target whatever the enables say, an incomplete one
reads Mesa's fallback texel (0, 0, 0, 1), and the texturing built-ins
(gl_TextureMatrix[], gl_MultiTexCoordN, gl_TexCoord[], gl_TextureEnvColor[],
gl_EyePlaneS.., gl_ObjectPlaneS..) hold every unit's state."""
import numpy as np
import pytest

from test_glsl import _perspective, _program

RNG = np.random.default_rng(20261215)
BASE = RNG.integers(0, 256, (8, 8, 4), dtype=np.uint8)
LIGHT = RNG.integers(0, 256, (4, 4), dtype=np.uint8)

VS = """
void main() {
    gl_TexCoord[0] = gl_TextureMatrix[0] * gl_MultiTexCoord0;
    gl_TexCoord[1] = gl_TextureMatrix[1] * gl_MultiTexCoord1;
    gl_FrontColor = gl_Color;
    gl_Position = ftransform();
}
"""
FS = """
uniform sampler2D base;
uniform sampler2D light;
void main() {
    gl_FragColor = texture2D(base, gl_TexCoord[0].st)
                 * texture2D(light, gl_TexCoord[1].st).r * gl_Color;
}
"""


def _textures(GL):
    names = GL.glGenTextures(2)
    GL.glActiveTexture(GL.GL_TEXTURE0)
    GL.glBindTexture(GL.GL_TEXTURE_2D, names[0])
    GL.glTexParameteri(GL.GL_TEXTURE_2D, GL.GL_TEXTURE_MIN_FILTER, GL.GL_LINEAR)
    GL.glTexImage2D(GL.GL_TEXTURE_2D, 0, GL.GL_RGBA, 8, 8, 0, GL.GL_RGBA, GL.GL_UNSIGNED_BYTE,
                    BASE)
    GL.glActiveTexture(GL.GL_TEXTURE1)
    GL.glBindTexture(GL.GL_TEXTURE_2D, names[1])
    GL.glTexParameteri(GL.GL_TEXTURE_2D, GL.GL_TEXTURE_MIN_FILTER, GL.GL_NEAREST)
    GL.glPixelStorei(GL.GL_UNPACK_ALIGNMENT, 1)
    GL.glTexImage2D(GL.GL_TEXTURE_2D, 0, GL.GL_LUMINANCE, 4, 4, 0, GL.GL_LUMINANCE,
                    GL.GL_UNSIGNED_BYTE, LIGHT)
    GL.glMatrixMode(GL.GL_TEXTURE)
    GL.glRotatef(25.0, 0.0, 0.0, 1.0)  # unit 1's texture matrix
    GL.glActiveTexture(GL.GL_TEXTURE0)
    GL.glScalef(1.5, 0.75, 1.0)  # unit 0's
    GL.glMatrixMode(GL.GL_MODELVIEW)
    return names


def _quad(GL):
    GL.glBegin(GL.GL_QUADS)
    for s, t, x, y in ((0, 0, -1, -1), (2, 0, 1, -1), (2, 2, 1, 1), (0, 2, -1, 1)):
        GL.glColor3f(0.5 + 0.2 * s, 0.9, 1.0 - 0.3 * t)
        GL.glMultiTexCoord2f(GL.GL_TEXTURE0, s, t)
        GL.glMultiTexCoord2f(GL.GL_TEXTURE1, s * 0.5, t * 0.5)
        GL.glVertex2f(x, y)
    GL.glEnd()


@pytest.mark.parametrize("swap", [False, True], ids=["units", "swapped-units"])
def test_two_samplers_with_texture_matrices(check, swap):
    def scene(GL, GLU):
        _textures(GL)
        prog = _program(GL, VS, FS)
        GL.glUseProgram(prog)
        # swapped: each sampler reads the other unit's texture
        GL.glUniform1i(GL.glGetUniformLocation(prog, "base"), 1 if swap else 0)
        GL.glUniform1i(GL.glGetUniformLocation(prog, "light"), 0 if swap else 1)
        _perspective(GL, GLU)
        _quad(GL)
        GL.glUseProgram(0)
    expected, _ = check(scene)
    assert len(np.unique(expected.reshape(-1, 4), axis=0)) > 100


def test_samplers_ignore_the_enables_and_incomplete_reads_the_fallback(check):
    """No glEnable(GL_TEXTURE_2D) anywhere; unit 1's texture is made
    incomplete (mipmapped minification, one level): its sampler reads
    (0, 0, 0, 1), so only gl_Color's alpha-free product stays."""
    fs = FS.replace("* gl_Color;", "+ gl_Color * 0.25;")

    def scene(GL, GLU):
        _textures(GL)
        GL.glActiveTexture(GL.GL_TEXTURE1)
        GL.glTexParameteri(GL.GL_TEXTURE_2D, GL.GL_TEXTURE_MIN_FILTER,
                           GL.GL_LINEAR_MIPMAP_LINEAR)
        GL.glActiveTexture(GL.GL_TEXTURE0)
        prog = _program(GL, VS, fs)
        GL.glUseProgram(prog)
        GL.glUniform1i(GL.glGetUniformLocation(prog, "base"), 0)
        GL.glUniform1i(GL.glGetUniformLocation(prog, "light"), 1)
        _perspective(GL, GLU)
        _quad(GL)
        GL.glUseProgram(0)
    expected, _ = check(scene)
    assert len(np.unique(expected.reshape(-1, 4), axis=0)) > 4


def test_env_colors_and_texgen_planes_as_uniforms(check):
    vs = """
varying vec4 planes;
void main() {
    planes = vec4(dot(gl_Vertex, gl_ObjectPlaneS[2]), dot(gl_Vertex, gl_ObjectPlaneT[0]),
                  dot(gl_ModelViewMatrix * gl_Vertex, gl_EyePlaneS[1]),
                  dot(gl_ModelViewMatrix * gl_Vertex, gl_EyePlaneR[3]));
    gl_Position = ftransform();
}
"""
    fs = """
varying vec4 planes;
void main() {
    gl_FragColor = fract(planes) * 0.5 + gl_TextureEnvColor[1] * 0.25
                 + gl_TextureEnvColor[3] * 0.25;
}
"""

    def scene(GL, GLU):
        GL.glActiveTexture(GL.GL_TEXTURE1)
        GL.glTexEnvfv(GL.GL_TEXTURE_ENV, GL.GL_TEXTURE_ENV_COLOR, [0.9, 0.2, 0.4, 1.0])
        GL.glTexGenfv(GL.GL_S, GL.GL_EYE_PLANE, [0.5, 1.5, 0.25, 0.1])  # under the identity
        GL.glActiveTexture(GL.GL_TEXTURE2)
        GL.glTexGenfv(GL.GL_S, GL.GL_OBJECT_PLANE, [1.5, -0.5, 0.3, 0.2])
        GL.glActiveTexture(GL.GL_TEXTURE3)
        GL.glTexEnvfv(GL.GL_TEXTURE_ENV, GL.GL_TEXTURE_ENV_COLOR, [0.1, 0.7, 0.3, 0.5])
        GL.glRotatef(30.0, 0.0, 0.0, 1.0)  # the eye plane below is transformed by it
        GL.glTexGenfv(GL.GL_R, GL.GL_EYE_PLANE, [0.2, -1.0, 0.5, 0.3])
        GL.glLoadIdentity()
        GL.glActiveTexture(GL.GL_TEXTURE0)
        GL.glTexGenfv(GL.GL_T, GL.GL_OBJECT_PLANE, [-0.7, 1.2, 0.0, 0.4])
        prog = _program(GL, vs, fs)
        GL.glUseProgram(prog)
        _perspective(GL, GLU)
        GL.glBegin(GL.GL_TRIANGLES)
        for x, y in ((-1, -1), (1, -1), (0, 1)):
            GL.glVertex2f(x, y)
        GL.glEnd()
        GL.glUseProgram(0)
    expected, _ = check(scene)
    assert len(np.unique(expected.reshape(-1, 4), axis=0)) > 20
