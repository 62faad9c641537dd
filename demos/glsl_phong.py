"""The visual-appearance lecture's GLSL Phong shaders on a teapot, in PyOpenGL + GLUT.

The shaders are the lecture's (shared/seed/visual-appearance-lecture.txt,
"Simple vertex shader" and "Phong fragment shader"), GLSL 1.10 reading GL's
built-in state (gl_ModelViewMatrix, gl_LightSource, gl_FrontLightProduct...),
so glLight and glMaterial still set what they draw with.  Fixed here:

* the diffuse term was declared as ``Id`` and then used as ``Idi`` and
  ``Idiff``: one name, ``Idiff``;
* the half vector was ``normalize(L + N)``; Blinn's half vector lies between
  the light and the eye: ``normalize(L + E)``;
* the interpolated normal is renormalized per fragment (the lecture's
  "interpolated (and normalized)"; its simple fragment shader does it);
* ``0.3 * shininess`` belongs to the reflection-vector form (R . E) the slide
  was adapted from; with the half vector the exponent is the shininess
  itself, as in GL's lighting equation;
* L was ``position.xyz - v``, right only for a positional light; with w = 0
  the position is a direction: ``position.xyz - v * position.w``;
* GL adds the emission and the light-model ambient
  (``gl_FrontLightModelProduct.sceneColor``) and gives no highlight on the
  unlit side; so does this shader.

    s     the shader on / off (off: GL's own per-vertex lighting, to compare)
    Esc   quit
"""
import sys

from OpenGL.GL import *
from OpenGL.GL import shaders
from OpenGL.GLU import *
from OpenGL.GLUT import *

VERTEX_SHADER = """
varying vec3 N;
varying vec3 v;
void main(void) {
    v = vec3(gl_ModelViewMatrix * gl_Vertex);
    N = normalize(gl_NormalMatrix * gl_Normal);
    gl_Position = gl_ModelViewProjectionMatrix * gl_Vertex;
}
"""

FRAGMENT_SHADER = """
varying vec3 N;
varying vec3 v;
void main(void) {
    vec3 n = normalize(N);
    vec3 L = normalize(gl_LightSource[0].position.xyz - v * gl_LightSource[0].position.w);
    vec3 E = normalize(-v); // EyePos is (0,0,0)
    vec3 H = normalize(L + E);
    // calculate Ambient Term:
    vec4 Iamb = gl_FrontLightProduct[0].ambient;
    // calculate Diffuse Term:
    float nl = dot(n, L);
    vec4 Idiff = gl_FrontLightProduct[0].diffuse * max(nl, 0.0);
    Idiff = clamp(Idiff, 0.0, 1.0);
    // calculate Specular Term:
    vec4 Ispec = nl > 0.0 ? gl_FrontLightProduct[0].specular
        * pow(max(dot(n, H), 0.0), gl_FrontMaterial.shininess) : vec4(0.0);
    Ispec = clamp(Ispec, 0.0, 1.0);
    // write Total Color:
    gl_FragColor = gl_FrontLightModelProduct.sceneColor + Iamb + Idiff + Ispec;
    gl_FragColor.a = gl_FrontMaterial.diffuse.a;
}
"""

program = None
use_shader = True


def init():
    global program
    glClearColor(0.12, 0.12, 0.15, 1.0)
    glEnable(GL_DEPTH_TEST)
    glEnable(GL_NORMALIZE)
    glLightfv(GL_LIGHT0, GL_POSITION, [2.0, 2.5, 3.0, 1.0])  # eye space: set before any view
    glLightfv(GL_LIGHT0, GL_AMBIENT, [0.1, 0.1, 0.1, 1.0])
    glEnable(GL_LIGHTING)
    glEnable(GL_LIGHT0)
    glMaterialfv(GL_FRONT, GL_AMBIENT, [0.2, 0.05, 0.05, 1.0])
    glMaterialfv(GL_FRONT, GL_DIFFUSE, [0.7, 0.15, 0.1, 1.0])
    glMaterialfv(GL_FRONT, GL_SPECULAR, [0.9, 0.9, 0.9, 1.0])
    glMaterialf(GL_FRONT, GL_SHININESS, 40.0)
    program = shaders.compileProgram(
        shaders.compileShader(VERTEX_SHADER, GL_VERTEX_SHADER),
        shaders.compileShader(FRAGMENT_SHADER, GL_FRAGMENT_SHADER))


def display():
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT)
    glLoadIdentity()
    glTranslatef(0.0, -0.1, -4.0)
    glRotatef(25.0, 1.0, 0.0, 0.0)
    glRotatef(-30.0, 0.0, 1.0, 0.0)
    glEnable(GL_LIGHTING)
    glUseProgram(program if use_shader else 0)
    glFrontFace(GL_CW)  # freeglut's teapot winds its front faces clockwise
    glutSolidTeapot(1.0)
    glFrontFace(GL_CCW)
    glUseProgram(0)
    glDisable(GL_LIGHTING)
    glColor3f(1.0, 1.0, 0.8)
    glWindowPos2i(6, 6)
    label = "GLSL Phong (the lecture's shader)" if use_shader else "fixed-function Gouraud"
    for ch in label:
        glutBitmapCharacter(GLUT_BITMAP_HELVETICA_12, ord(ch))
    glutSwapBuffers()


def reshape(w, h):
    glViewport(0, 0, w, h)
    glMatrixMode(GL_PROJECTION)
    glLoadIdentity()
    gluPerspective(40.0, w / max(h, 1), 1.0, 20.0)
    glMatrixMode(GL_MODELVIEW)


def keyboard(key, x, y):
    global use_shader
    if key == b"\x1b":
        sys.exit(0)
    if key == b"s":
        use_shader = not use_shader
        glutPostRedisplay()


glutInit(sys.argv)
glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGB | GLUT_DEPTH)
glutInitWindowSize(400, 300)
glutCreateWindow(b"glsl_phong")
init()
glutDisplayFunc(display)
glutReshapeFunc(reshape)
glutKeyboardFunc(keyboard)
glutMainLoop()
