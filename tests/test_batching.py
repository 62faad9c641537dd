"""Display-list calls batched into instanced draws (renderer.draw_list),
against Mesa pixel for pixel, and the counters that show the batching.

Each scene calls one prebuilt list many times with only values changed in
between (matrices, materials, current color), the way the issue-13
benchmark's 400-object scene does, then breaks the batch in the ways a
program does: immediate mode in between, a projection or light change, a
glPushAttrib/glPopAttrib, a non-affine matrix, a clip plane...  The
frames must equal Mesa's exactly (off_threshold=0)."""
import pytest

import fixedfunc
from fixedfunc import gl as G

EXACT = dict(off_threshold=0, max_off_fraction=0.0)

_FACES = (((0, 0, 1), ((-1, -1, 1), (1, -1, 1), (1, 1, 1), (-1, 1, 1))),
          ((0, 0, -1), ((-1, -1, -1), (-1, 1, -1), (1, 1, -1), (1, -1, -1))),
          ((0, 1, 0), ((-1, 1, -1), (-1, 1, 1), (1, 1, 1), (1, 1, -1))),
          ((0, -1, 0), ((-1, -1, -1), (1, -1, -1), (1, -1, 1), (-1, -1, 1))),
          ((1, 0, 0), ((1, -1, -1), (1, 1, -1), (1, 1, 1), (1, -1, 1))),
          ((-1, 0, 0), ((-1, -1, -1), (-1, -1, 1), (-1, 1, 1), (-1, 1, -1))))


def _cube_list(gl, texcoords=False):
    cube = gl.glGenLists(1)
    gl.glNewList(cube, gl.GL_COMPILE)
    gl.glBegin(gl.GL_QUADS)
    for n, corners in _FACES:
        gl.glNormal3f(*n)
        for k, v in enumerate(corners):
            if texcoords:
                gl.glTexCoord2f(float(k in (1, 2)), float(k in (2, 3)))
            gl.glVertex3f(*v)
    gl.glEnd()
    gl.glEndList()
    return cube


def _view(gl, glu):
    gl.glMatrixMode(gl.GL_PROJECTION)
    gl.glLoadIdentity()
    glu.gluPerspective(40.0, 1.0, 1.0, 40.0)
    gl.glMatrixMode(gl.GL_MODELVIEW)
    gl.glLoadIdentity()
    gl.glTranslatef(0.0, 0.0, -14.0)
    gl.glRotatef(25.0, 1.0, 1.0, 0.0)
    gl.glEnable(gl.GL_DEPTH_TEST)


def _lit(gl):
    gl.glEnable(gl.GL_LIGHTING)
    gl.glEnable(gl.GL_LIGHT0)
    gl.glLightfv(gl.GL_LIGHT0, gl.GL_POSITION, [1.0, 1.0, 2.0, 0.0])


def _color(k):
    return [(k % 7) / 7.0, (k % 5) / 5.0, (k % 3) / 3.0, 1.0]


def _objects(gl, cube, n=16, between=None, scale=0.35):
    for k in range(n):
        gl.glPushMatrix()
        gl.glTranslatef(-3.0 + 2.0 * (k % 4), -3.0 + 2.0 * (k // 4), 0.0)
        gl.glScalef(scale, scale, scale)
        gl.glMaterialfv(gl.GL_FRONT_AND_BACK, gl.GL_DIFFUSE, _color(k))
        if between is not None:
            between(gl, k)
        gl.glCallList(cube)
        gl.glPopMatrix()


def _scene(between=None, setup=None, texcoords=False, scale=0.35, lit=True):
    def scene(gl, glu):
        _view(gl, glu)
        if lit:
            _lit(gl)
        if setup is not None:
            setup(gl, glu)
        cube = _cube_list(gl, texcoords)
        _objects(gl, cube, between=between, scale=scale)
    return scene


def _immediate(gl, k):
    if k % 3 == 1:
        gl.glBegin(gl.GL_TRIANGLES)
        gl.glNormal3f(0.0, 0.0, 1.0)
        gl.glVertex3f(-2.0, -2.0, 1.5)
        gl.glVertex3f(2.0, -2.0, 1.5)
        gl.glVertex3f(0.0, 2.0, 1.5)
        gl.glEnd()


def _projection_change(gl, k):
    if k == 7:
        gl.glMatrixMode(gl.GL_PROJECTION)
        gl.glLoadIdentity()
        gl.glFrustum(-0.4, 0.4, -0.4, 0.4, 1.0, 40.0)
        gl.glMatrixMode(gl.GL_MODELVIEW)


def _light_move(gl, k):
    if k % 5 == 2:
        # (transformed by the modelview of the moment: each object's own)
        gl.glLightfv(gl.GL_LIGHT0, gl.GL_POSITION, [0.5, -1.0, 2.0, 1.0])


def _push_pop(gl, k):
    if k % 4 == 0:
        gl.glPushAttrib(gl.GL_LIGHTING_BIT)
        gl.glMaterialfv(gl.GL_FRONT, gl.GL_EMISSION, [0.3, 0.0, 0.2, 1.0])
        gl.glPopAttrib()
    elif k % 4 == 1:
        gl.glPushAttrib(gl.GL_ENABLE_BIT)
        gl.glEnable(gl.GL_LIGHT1)
        gl.glDisable(gl.GL_DEPTH_TEST)
        gl.glPopAttrib()


def _non_affine(gl, k):
    if k % 3 == 0:
        gl.glMultMatrixf([1.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.05 * k,
                          0.0, 0.0, 1.0, 0.02, 0.0, 0.0, 0.0, 1.0])


def _scaled(gl, k):
    gl.glScalef(1.0 + 0.1 * k, 1.0 + 0.1 * k, 1.0 + 0.1 * k)


def _shininess(gl, k):
    gl.glMaterialf(gl.GL_FRONT, gl.GL_SHININESS, (0.0, 0.0, 10.0, 40.0)[k % 4 // 1])
    gl.glMaterialfv(gl.GL_FRONT, gl.GL_SPECULAR, [0.1 * (k % 8), 0.8, 0.6, 1.0])


def _material_forms(gl, k):
    """glMaterialfv of each face and color pname between the calls, in the
    argument forms a program passes (State.material's short path takes the
    lists and tuples of four; a numpy array, three values (alpha 0) or the
    shininess take the long one)."""
    import numpy as np
    face = (gl.GL_FRONT, gl.GL_BACK, gl.GL_FRONT_AND_BACK)[k % 3]
    pname = (gl.GL_AMBIENT_AND_DIFFUSE, gl.GL_EMISSION, gl.GL_SPECULAR, gl.GL_AMBIENT)[k % 4]
    value = [0.1 * (k % 5), 0.5, 0.3 + 0.04 * k, 0.75]
    form = k % 5
    if form == 0:
        value = tuple(value)
    elif form == 1:
        value = np.array(value, np.float32)
    elif form == 2:
        value = value[:3]
    gl.glMaterialfv(face, pname, value)
    if form == 3:
        gl.glMaterialfv(gl.GL_FRONT, gl.GL_SHININESS, [4.0 * k])


def _color_material(gl, k):
    gl.glColor3f(*_color(k + 3)[:3])


def _setup_two_side(gl, glu):
    gl.glLightModeli(gl.GL_LIGHT_MODEL_TWO_SIDE, 1)
    gl.glMaterialfv(gl.GL_BACK, gl.GL_AMBIENT, [0.1, 0.6, 0.1, 1.0])
    gl.glDisable(gl.GL_DEPTH_TEST)  # (the far faces show through: back faces)
    gl.glEnable(gl.GL_BLEND)
    gl.glBlendFunc(gl.GL_SRC_ALPHA, gl.GL_ONE_MINUS_SRC_ALPHA)


def _setup_normalize(gl, glu):
    gl.glEnable(gl.GL_NORMALIZE)


def _setup_rescale(gl, glu):
    gl.glEnable(gl.GL_RESCALE_NORMAL)


def _setup_color_material(gl, glu):
    gl.glEnable(gl.GL_COLOR_MATERIAL)
    gl.glColorMaterial(gl.GL_FRONT_AND_BACK, gl.GL_AMBIENT_AND_DIFFUSE)


def _setup_color_material_diffuse(gl, glu):
    gl.glLightModeli(gl.GL_LIGHT_MODEL_TWO_SIDE, 1)
    gl.glEnable(gl.GL_COLOR_MATERIAL)
    gl.glColorMaterial(gl.GL_FRONT, gl.GL_DIFFUSE)


def _setup_flat(gl, glu):
    gl.glShadeModel(gl.GL_FLAT)


def _pop_current(gl, k):
    if k % 3 == 0:
        gl.glPushAttrib(gl.GL_CURRENT_BIT)
        gl.glColor3f(0.9, 0.1, 0.1)
        gl.glPopAttrib()
    elif k % 3 == 1:
        gl.glColor3f(*_color(k)[:3])


def _setup_fog(gl, glu):
    gl.glEnable(gl.GL_FOG)
    gl.glFogi(gl.GL_FOG_MODE, gl.GL_LINEAR)
    gl.glFogf(gl.GL_FOG_START, 10.0)
    gl.glFogf(gl.GL_FOG_END, 18.0)
    gl.glFogfv(gl.GL_FOG_COLOR, [0.3, 0.3, 0.5, 1.0])


def _setup_texture(gl, glu):
    import numpy as np
    image = np.random.default_rng(5).integers(0, 256, (8, 8, 3), dtype=np.uint8)
    tex = gl.glGenTextures(1)
    gl.glBindTexture(gl.GL_TEXTURE_2D, tex)
    gl.glTexParameteri(gl.GL_TEXTURE_2D, gl.GL_TEXTURE_MIN_FILTER, gl.GL_NEAREST)
    gl.glTexParameteri(gl.GL_TEXTURE_2D, gl.GL_TEXTURE_MAG_FILTER, gl.GL_NEAREST)
    gl.glTexImage2D(gl.GL_TEXTURE_2D, 0, gl.GL_RGB, 8, 8, 0, gl.GL_RGB, gl.GL_UNSIGNED_BYTE,
                    image)
    gl.glEnable(gl.GL_TEXTURE_2D)


def _setup_clip(gl, glu):
    gl.glClipPlane(gl.GL_CLIP_PLANE0, [1.0, 0.3, 0.0, 0.5])
    gl.glEnable(gl.GL_CLIP_PLANE0)


def _setup_two_textures(gl, glu):
    import numpy as np
    for name, seed in ((1, 5), (2, 6)):
        image = np.random.default_rng(seed).integers(0, 256, (8, 8, 3), dtype=np.uint8)
        gl.glBindTexture(gl.GL_TEXTURE_2D, name)
        gl.glTexParameteri(gl.GL_TEXTURE_2D, gl.GL_TEXTURE_MIN_FILTER, gl.GL_NEAREST)
        gl.glTexParameteri(gl.GL_TEXTURE_2D, gl.GL_TEXTURE_MAG_FILTER, gl.GL_NEAREST)
        gl.glTexImage2D(gl.GL_TEXTURE_2D, 0, gl.GL_RGB, 8, 8, 0, gl.GL_RGB,
                        gl.GL_UNSIGNED_BYTE, image)
    gl.glEnable(gl.GL_TEXTURE_2D)


def _rebind(gl, k):
    gl.glBindTexture(gl.GL_TEXTURE_2D, 1 + k % 3 // 2)


def _setup_outlined(gl, glu):
    gl.glPolygonMode(gl.GL_FRONT, gl.GL_LINE)


def _edge_flags(gl, k):
    gl.glEdgeFlag(k % 3 != 0)  # (a list's vertices take the current flag)


def _unfilled_some(gl, k):
    gl.glPolygonMode(gl.GL_FRONT, gl.GL_LINE if k % 5 == 3 else gl.GL_FILL)


SCENES = {
    "plain": _scene(),
    "immediate_between": _scene(_immediate),
    "two_side": _scene(setup=_setup_two_side),
    "projection_change": _scene(_projection_change),
    "light_move": _scene(_light_move),
    "push_pop_attrib": _scene(_push_pop),
    "non_affine": _scene(_non_affine),
    "normalize": _scene(_scaled, _setup_normalize),
    "rescale_normal": _scene(_scaled, _setup_rescale),
    "unnormalized_scale": _scene(_scaled),
    "shininess": _scene(_shininess),
    "material_faces_and_forms": _scene(_material_forms, _setup_two_side),
    "color_material": _scene(_color_material, _setup_color_material),
    "color_material_pop_current": _scene(_pop_current, _setup_color_material),
    "color_material_front_diffuse": _scene(_color_material, _setup_color_material_diffuse),
    "unlit_flat_colors": _scene(_color_material, _setup_flat, lit=False),
    "unlit_textured_colors": _scene(_color_material, _setup_texture, texcoords=True, lit=False),
    "fog": _scene(setup=_setup_fog),
    "texture": _scene(setup=_setup_texture, texcoords=True),
    "clip_plane": _scene(setup=_setup_clip, scale=0.9),
    "texture_rebind": _scene(_rebind, _setup_two_textures, texcoords=True),
    "unfilled_between": _scene(_unfilled_some),  # (those draw now: draw_list)
    "edge_flag_outlined": _scene(_edge_flags, _setup_outlined, lit=False),
}


@pytest.mark.parametrize("name", list(SCENES))
def test_batched_list_calls_match_mesa(check, name):
    check(SCENES[name], 48, 48, name=f"batching-{name}", **EXACT)


def test_overlapping_translucent_instances_in_order(check):
    """Instances that overlap, blended with no depth test: each is drawn
    after the one before it, as separate draws are."""
    def scene(gl, glu):
        _view(gl, glu)
        _lit(gl)
        gl.glDisable(gl.GL_DEPTH_TEST)
        gl.glEnable(gl.GL_BLEND)
        gl.glBlendFunc(gl.GL_SRC_ALPHA, gl.GL_ONE_MINUS_SRC_ALPHA)
        cube = _cube_list(gl)
        for k in range(12):
            gl.glPushMatrix()
            gl.glTranslatef(-1.5 + 0.25 * k, -1.0 + 0.15 * k, 0.1 * k)
            gl.glRotatef(15.0 * k, 0.0, 1.0, 0.0)
            gl.glMaterialfv(gl.GL_FRONT, gl.GL_DIFFUSE, _color(k)[:3] + [0.3 + 0.05 * k])
            gl.glCallList(cube)
            gl.glPopMatrix()
    check(scene, 48, 48, **EXACT)


def test_more_calls_than_one_draw_holds(check):
    """430 calls in a row (more than two draws' worth of instances on
    llvmpipe), each its own color at its own place in a grid: the draws
    split where the instances run out, every instance with its call's
    matrix and material (draw_list's shortcut included)."""
    def scene(gl, glu):
        _view(gl, glu)
        _lit(gl)
        cube = _cube_list(gl)
        for k in range(430):
            gl.glPushMatrix()
            gl.glTranslatef(-3.3 + 0.3 * (k % 22), -3.2 + 0.33 * (k // 22), 0.0)
            gl.glScalef(0.11, 0.11, 0.11)
            gl.glMaterialfv(gl.GL_FRONT, gl.GL_DIFFUSE, _color(k))
            gl.glCallList(cube)
            gl.glPopMatrix()
    check(scene, 64, 64, **EXACT)


def test_nested_and_plural_calls_match_mesa(check):
    """A list calling the object's list, glCallLists with a base, and a
    list redefined and deleted while calls of it are pending."""
    def scene(gl, glu):
        _view(gl, glu)
        _lit(gl)
        cube = _cube_list(gl)
        outer = gl.glGenLists(1)
        gl.glNewList(outer, gl.GL_COMPILE)
        gl.glCallList(cube)
        gl.glTranslatef(0.0, 0.0, 1.5)
        gl.glCallList(cube)
        gl.glEndList()
        _objects(gl, outer, n=4)
        gl.glListBase(cube - 1)
        gl.glPushMatrix()
        gl.glTranslatef(-2.0, 2.5, 0.0)
        gl.glScalef(0.3, 0.3, 0.3)
        gl.glCallLists([1, 1])
        gl.glPopMatrix()
        gl.glTranslatef(2.0, 2.5, 0.0)
        gl.glScalef(0.3, 0.3, 0.3)
        gl.glCallList(cube)
        gl.glNewList(cube, gl.GL_COMPILE)  # (the pending calls drew the old cube)
        gl.glBegin(gl.GL_TRIANGLES)
        gl.glNormal3f(0.0, 0.0, 1.0)
        for v in ((-1, -1, 0), (1, -1, 0), (0, 1, 0)):
            gl.glVertex3f(*v)
        gl.glEnd()
        gl.glEndList()
        gl.glTranslatef(0.0, -3.0, 0.0)
        gl.glCallList(cube)
        gl.glCallList(outer)
        gl.glDeleteLists(cube, 1)
        gl.glTranslatef(-3.0, 0.0, 0.0)
        gl.glCallList(outer)  # (nothing: its inner list is gone)
    check(scene, 48, 48, **EXACT)


def test_unlit_current_color_between_calls(check):
    """Unlit, a glColor before some calls: the list sets no color, so each
    call draws with the current color, which goes per instance."""
    def scene(gl, glu):
        _view(gl, glu)
        cube = _cube_list(gl)
        for k in range(12):
            gl.glPushMatrix()
            gl.glTranslatef(-3.0 + 2.0 * (k % 4), -2.0 + 2.0 * (k // 4), 0.0)
            gl.glScalef(0.4, 0.4, 0.4)
            if k % 2:
                gl.glColor3f(*_color(k)[:3])
            gl.glCallList(cube)
            gl.glPopMatrix()
        gl.glColor3f(1.0, 0.0, 0.0)  # (after the last call: not the calls' color)
        gl.glFlush()
    check(scene, 48, 48, **EXACT)


def _frame(cube):
    G.glClear(G.GL_COLOR_BUFFER_BIT | G.GL_DEPTH_BUFFER_BIT)
    _objects(G, cube, n=40)


def test_counters_list_calls_become_few_draws():
    """40 calls of one list, each with its own matrix and material: one
    draw per slot-array's worth of instances; a second frame compiles
    nothing and uploads only the matrices and the changed material."""
    from fixedfunc import glu
    with fixedfunc.headless(32, 32, backend="egl") as ctx:
        _view(G, glu)
        _lit(G)
        cube = _cube_list(G)
        _frame(cube)
        G.glFinish()
        before = dict(ctx.stats)
        _frame(cube)
        G.glFinish()
        after = ctx.stats
        draws = after["draws"] - before["draws"]
        slots = ctx.renderer.max_instances
        assert draws == -(-40 // slots)
        assert after["compiles"] == before["compiles"]  # values changed, not the key
        # Per draw: u_mvp, u_modelview, u_normal (the instances' matrices) and
        # the material uniforms where the first instance's differ from the
        # last draw's; nothing else (the lights did not change).
        assert after["uploads"] - before["uploads"] <= draws * 9
        # A frame that repeats the last draw's state uploads nothing.
        G.glCallList(cube)
        G.glFinish()
        G.glCallList(cube)
        G.glFinish()
        again = ctx.stats["uploads"]
        G.glCallList(cube)
        G.glFinish()
        assert ctx.stats["uploads"] == again
    ctx.release()


def test_counters_batch_breaks_only_on_state():
    """A light change between calls ends the batch; glMaterial and glColor
    (with color material too) do not."""
    from fixedfunc import glu
    with fixedfunc.headless(32, 32, backend="egl") as ctx:
        _view(G, glu)
        _lit(G)
        cube = _cube_list(G)
        G.glFinish()
        d0 = ctx.stats["draws"]
        for k in range(6):
            G.glMaterialfv(G.GL_FRONT, G.GL_DIFFUSE, _color(k))
            G.glCallList(cube)
        G.glFinish()
        d1 = ctx.stats["draws"]
        assert d1 - d0 == 1
        G.glEnable(G.GL_COLOR_MATERIAL)
        for k in range(6):
            G.glColor4fv(_color(k))
            G.glCallList(cube)
        G.glFinish()
        assert ctx.stats["draws"] - d1 == 1
        G.glDisable(G.GL_COLOR_MATERIAL)
        d1 = ctx.stats["draws"]
        for k in range(6):
            G.glLightfv(G.GL_LIGHT0, G.GL_DIFFUSE, _color(k))
            G.glCallList(cube)
        G.glFinish()
        assert ctx.stats["draws"] - d1 == 6
    ctx.release()


def test_slot_arrays_fit_the_uniform_space():
    """The instances a context gives an instanced list draw
    (ProgramCache.instance_slots, 200 on llvmpipe) leave room for every per-slot array at once: a slot
    program (palette) with eight lights, fog, point attenuation, a clip
    plane and texture slots links, its arrays as long as the slots; and a
    draw of fewer slots writes only those (ProgramBase.set), the frame
    still Mesa's (the batching scenes above)."""
    from fixedfunc import glu
    ctx = fixedfunc.headless(16, 16, backend="egl")
    try:
        G.glEnable(G.GL_LIGHTING)
        for i in range(8):
            G.glEnable(G.GL_LIGHT0 + i)
        G.glEnable(G.GL_FOG)
        G.glBindTexture(G.GL_TEXTURE_2D, 1)
        G.glTexImage2D(G.GL_TEXTURE_2D, 0, G.GL_RGB, 1, 1, 0, G.GL_RGB, G.GL_UNSIGNED_BYTE,
                       b"\xff\x80\x00")
        G.glEnable(G.GL_TEXTURE_2D)
        G.glPointParameterfv(G.GL_POINT_DISTANCE_ATTENUATION, [1.0, 0.5, 0.0])
        G.glClipPlane(G.GL_CLIP_PLANE0, [1.0, 0.3, 0.0, 0.9])
        G.glEnable(G.GL_CLIP_PLANE0)
        G.glBegin(G.GL_POINTS)
        G.glVertex3f(0.0, 0.0, 0.0)
        G.glEnd()
        G.glFinish()
        key = ctx.renderer.programs.keys()[-1]
        assert key.points and key.fog and key.raster == ("point_atten",)
        heavy = key._replace(palette=2, texture=key.texture._replace(slots=1),
                             lighting=key.lighting._replace(object_space=0))
        slots = ctx.renderer.max_instances
        assert slots == 200 and ctx.renderer.max_slots == 128
        program = ctx.renderer.programs.get(heavy)  # (a link failure raises)
        for name in ("u_mvp", "u_normal", "u_point_eye_z", "u_fog_eye_z"):
            assert program.uniforms[name][1] == 4 * program.uniforms[name][0].dimension * slots
        assert program.raw is ctx.renderer.raw
    finally:
        ctx.release()
