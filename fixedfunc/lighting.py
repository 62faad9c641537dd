"""Lights, materials, the light model and color material (GL 2.1 section 2.14).

State only: validation the way Mesa validates (src/mesa/main/light.c), the
values GL stores, and the glGetLight / glGetMaterial answers.  The equation
itself is GLSL (shaders/lighting_pars.glsl); what shapes that code goes into
the program key (see statekey.lighting_key).

Changes bump ``serial`` (lights and light model) or ``material_serial``
(materials), so the renderer recomputes and uploads only what changed:
programs that switch materials between objects keep their light uniforms.
"""
import struct

from .errors import GL_INVALID_ENUM, GL_INVALID_VALUE
from .immediate import COLOR
from .matrix import f32, transform_direction, transform_point
from .constants import (
    GL_AMBIENT, GL_AMBIENT_AND_DIFFUSE, GL_BACK, GL_COLOR_INDEXES, GL_COLOR_MATERIAL,
    GL_CONSTANT_ATTENUATION, GL_DIFFUSE, GL_EMISSION, GL_FRONT, GL_FRONT_AND_BACK, GL_LIGHT0,
    GL_LIGHT_MODEL_AMBIENT, GL_LIGHT_MODEL_COLOR_CONTROL, GL_LIGHT_MODEL_LOCAL_VIEWER,
    GL_LIGHT_MODEL_TWO_SIDE, GL_LINEAR_ATTENUATION, GL_POSITION, GL_QUADRATIC_ATTENUATION,
    GL_SEPARATE_SPECULAR_COLOR, GL_SHININESS, GL_SINGLE_COLOR, GL_SPECULAR, GL_SPOT_CUTOFF,
    GL_SPOT_DIRECTION, GL_SPOT_EXPONENT,
)

MAX_LIGHTS = 8
_S4 = struct.Struct("4f")
_S4_pack, _S4_unpack = _S4.pack, _S4.unpack  # (glMaterialfv per object: store_color)
LIGHT_PNAMES = {  # pname -> number of values
    GL_AMBIENT: 4, GL_DIFFUSE: 4, GL_SPECULAR: 4, GL_POSITION: 4, GL_SPOT_DIRECTION: 3,
    GL_SPOT_EXPONENT: 1, GL_SPOT_CUTOFF: 1, GL_CONSTANT_ATTENUATION: 1,
    GL_LINEAR_ATTENUATION: 1, GL_QUADRATIC_ATTENUATION: 1,
}
LIGHT_COLORS = (GL_AMBIENT, GL_DIFFUSE, GL_SPECULAR)
MATERIAL_PNAMES = {
    GL_AMBIENT: 4, GL_DIFFUSE: 4, GL_SPECULAR: 4, GL_EMISSION: 4, GL_SHININESS: 1,
    GL_AMBIENT_AND_DIFFUSE: 4, GL_COLOR_INDEXES: 3,
}
MATERIAL_COLORS = (GL_AMBIENT, GL_DIFFUSE, GL_SPECULAR, GL_EMISSION, GL_AMBIENT_AND_DIFFUSE)
LIGHT_MODEL_PNAMES = {
    GL_LIGHT_MODEL_AMBIENT: 4, GL_LIGHT_MODEL_LOCAL_VIEWER: 1, GL_LIGHT_MODEL_TWO_SIDE: 1,
    GL_LIGHT_MODEL_COLOR_CONTROL: 1,
}
COLOR_MATERIAL_MODES = (GL_EMISSION, GL_AMBIENT, GL_DIFFUSE, GL_SPECULAR, GL_AMBIENT_AND_DIFFUSE)
FACES = (GL_FRONT, GL_BACK, GL_FRONT_AND_BACK)

# Material properties, in the order the key and the shaders number them.
EMISSION, AMBIENT, DIFFUSE, SPECULAR, SHININESS = range(5)
PROPERTY = {GL_EMISSION: (EMISSION,), GL_AMBIENT: (AMBIENT,), GL_DIFFUSE: (DIFFUSE,),
            GL_SPECULAR: (SPECULAR,), GL_SHININESS: (SHININESS,),
            GL_AMBIENT_AND_DIFFUSE: (AMBIENT, DIFFUSE)}
FACE_INDEXES = {GL_FRONT: (0,), GL_BACK: (1,), GL_FRONT_AND_BACK: (0, 1)}
# (face, color pname): the (face index, property) pairs glMaterial sets.
_COLOR_TARGETS = {(face, pname): tuple((f, p) for f in FACE_INDEXES[face] for p in PROPERTY[pname])
                  for face in FACES for pname in MATERIAL_COLORS}
# The same by pname, then face (State.material_color's, per object: two int
# look-ups cost less than building, hashing and comparing a tuple key).
_COLOR_TARGETS_BY_PNAME = {pname: {face: _COLOR_TARGETS[face, pname] for face in FACES}
                           for pname in MATERIAL_COLORS}


def _f32(x):
    return f32(float(x))


class Light:
    __slots__ = ("ambient", "diffuse", "specular", "position", "spot_direction",
                 "spot_exponent", "spot_cutoff", "attenuation")

    def __init__(self, index):
        # GL 2.1 table 6.11: light 0 is white, the others black.
        on = 1.0 if index == 0 else 0.0
        self.ambient = (0.0, 0.0, 0.0, 1.0)
        self.diffuse = (on, on, on, 1.0)
        self.specular = (on, on, on, 1.0)
        self.position = (0.0, 0.0, 1.0, 0.0)
        self.spot_direction = (0.0, 0.0, -1.0)
        self.spot_exponent = 0.0
        self.spot_cutoff = 180.0
        self.attenuation = (1.0, 0.0, 0.0)

    def copy(self):
        other = Light.__new__(Light)
        for name in Light.__slots__:
            setattr(other, name, getattr(self, name))
        return other

    # What changes the shape of the lighting code for this light.
    @property
    def directional(self):
        return self.position[3] == 0.0

    @property
    def spot(self):
        return self.spot_cutoff != 180.0

    @property
    def attenuated(self):
        return self.attenuation != (1.0, 0.0, 0.0)


_F02, _F08 = _f32(0.2), _f32(0.8)


class Material:
    __slots__ = ("props", "color_indexes")

    def __init__(self):
        # GL 2.1 table 6.12, indexed by EMISSION, AMBIENT, DIFFUSE, SPECULAR,
        # SHININESS (shininess is a 1-tuple).
        # GLfloat state: 0.2 and 0.8 are the float32 values (glGetDoublev
        # shows 0.20000000298...).
        self.props = [(0.0, 0.0, 0.0, 1.0), (_F02, _F02, _F02, 1.0), (_F08, _F08, _F08, 1.0),
                      (0.0, 0.0, 0.0, 1.0), (0.0,)]
        self.color_indexes = (0.0, 1.0, 1.0)

    def copy(self):
        other = Material.__new__(Material)
        other.props = list(self.props)
        other.color_indexes = self.color_indexes
        return other


class LightingState:
    """glLight, glLightModel, glMaterial, glColorMaterial and their queries."""

    def __init__(self, state):
        self.state = state  # for errors, the modelview and the current color
        self.lights = [Light(i) for i in range(MAX_LIGHTS)]
        self.materials = [Material(), Material()]  # front, back
        self.model_ambient = (_F02, _F02, _F02, 1.0)
        self.local_viewer = False
        self.two_side = False
        self.color_control = GL_SINGLE_COLOR
        self.color_material_face = GL_FRONT_AND_BACK
        self.color_material_mode = GL_AMBIENT_AND_DIFFUSE
        self.serial = 0
        self.material_serial = 0

    # -- helpers --------------------------------------------------------------
    def _changed(self, materials=False):
        # (pending list instances carry their own material: renderer.draw_list)
        self.state._touch(values=materials)
        if materials:
            self.material_serial += 1
        else:
            self.serial += 1

    def tracked(self):
        """(face index, property) pairs GL_COLOR_MATERIAL currently drives."""
        if not self.state.caps[GL_COLOR_MATERIAL]:
            return ()
        return tuple((f, p) for f in FACE_INDEXES[self.color_material_face]
                     for p in PROPERTY[self.color_material_mode])

    def sync_color_material(self):
        """Copy the current color into the tracked material properties.

        GL says the tracked properties *are* the current color while color
        material is on; fixedfunc draws them from the color attribute and
        writes them back here whenever the stored values become visible (a
        query, a change of mode, disabling it, pushing attributes).
        """
        tracked = self.tracked()
        if tracked and self.state.asm.color_set_since_freeze:
            color = tuple(_f32(v) for v in self.state.asm.current(COLOR))
            for face, prop in tracked:
                self.materials[face].props[prop] = color
            self.material_serial += 1

    # -- glLight --------------------------------------------------------------
    def light(self, light, pname, params):
        """glLight*v with float params (already converted from ints)."""
        index = light - GL_LIGHT0
        if not 0 <= index < MAX_LIGHTS or pname not in LIGHT_PNAMES:
            return self.state.error(GL_INVALID_ENUM)
        n = LIGHT_PNAMES[pname]
        params = tuple(float(v) for v in params[:n])
        if len(params) < n:
            raise ValueError(f"glLight with {n}-value pname got {len(params)} values")
        v = params[0]
        if pname == GL_SPOT_EXPONENT and not 0.0 <= v <= 128.0:
            return self.state.error(GL_INVALID_VALUE)
        if pname == GL_SPOT_CUTOFF and not (0.0 <= v <= 90.0 or v == 180.0):
            return self.state.error(GL_INVALID_VALUE)
        if pname in (GL_CONSTANT_ATTENUATION, GL_LINEAR_ATTENUATION,
                     GL_QUADRATIC_ATTENUATION) and v < 0.0:
            return self.state.error(GL_INVALID_VALUE)
        self._changed()
        lt = self.lights[index]
        if pname == GL_AMBIENT:
            lt.ambient = tuple(_f32(c) for c in params)
        elif pname == GL_DIFFUSE:
            lt.diffuse = tuple(_f32(c) for c in params)
        elif pname == GL_SPECULAR:
            lt.specular = tuple(_f32(c) for c in params)
        elif pname == GL_POSITION:
            # Stored in eye space, with the modelview of the moment (2.14.1).
            lt.position = transform_point(self.state.modelview.top, *params)
        elif pname == GL_SPOT_DIRECTION:
            lt.spot_direction = transform_direction(self.state.modelview.top, *params)
        elif pname == GL_SPOT_EXPONENT:
            lt.spot_exponent = _f32(v)
        elif pname == GL_SPOT_CUTOFF:
            lt.spot_cutoff = _f32(v)
        else:
            k = pname - GL_CONSTANT_ATTENUATION
            att = list(lt.attenuation)
            att[k] = _f32(v)
            lt.attenuation = tuple(att)

    def get_light(self, light, pname):
        """glGetLightfv's values, or None after an error."""
        index = light - GL_LIGHT0
        if not 0 <= index < MAX_LIGHTS or pname not in LIGHT_PNAMES:
            return self.state.error(GL_INVALID_ENUM)
        lt = self.lights[index]
        return {
            GL_AMBIENT: lt.ambient, GL_DIFFUSE: lt.diffuse, GL_SPECULAR: lt.specular,
            GL_POSITION: lt.position, GL_SPOT_DIRECTION: lt.spot_direction,
            GL_SPOT_EXPONENT: (lt.spot_exponent,), GL_SPOT_CUTOFF: (lt.spot_cutoff,),
            GL_CONSTANT_ATTENUATION: lt.attenuation[0:1],
            GL_LINEAR_ATTENUATION: lt.attenuation[1:2],
            GL_QUADRATIC_ATTENUATION: lt.attenuation[2:3],
        }[int(pname)]

    # -- glLightModel -------------------------------------------------------------
    def light_model(self, pname, params):
        if pname not in LIGHT_MODEL_PNAMES:
            return self.state.error(GL_INVALID_ENUM)
        if pname == GL_LIGHT_MODEL_COLOR_CONTROL:
            if params[0] not in (GL_SINGLE_COLOR, GL_SEPARATE_SPECULAR_COLOR):
                return self.state.error(GL_INVALID_ENUM)
            self._changed()
            self.color_control = int(params[0])
        elif pname == GL_LIGHT_MODEL_AMBIENT:
            self._changed()
            self.model_ambient = tuple(_f32(c) for c in params[:4])
        elif pname == GL_LIGHT_MODEL_LOCAL_VIEWER:
            self._changed()
            self.local_viewer = params[0] != 0
        else:
            self._changed()
            self.two_side = params[0] != 0

    # -- glMaterial -----------------------------------------------------------
    def check_material(self, face, pname, params):
        """Validate a glMaterial call: (face indexes, properties, values) or None."""
        if face not in FACES or pname not in MATERIAL_PNAMES:
            return self.state.error(GL_INVALID_ENUM)
        n = MATERIAL_PNAMES[pname]
        if n == 4 and len(params) >= 4:
            try:  # (a color: the four values rounded to GLfloat at once)
                return FACE_INDEXES[face], PROPERTY[pname], _S4.unpack(_S4.pack(*params[:4]))
            except (struct.error, OverflowError, TypeError):
                pass  # (one by one below, with Python's own errors)
        values = tuple(float(v) for v in params[:n])
        if len(values) < n:
            raise ValueError(f"glMaterial with a {n}-value pname got {len(values)} values")
        if pname == GL_SHININESS and not 0.0 <= values[0] <= 128.0:
            return self.state.error(GL_INVALID_VALUE)
        return FACE_INDEXES[face], PROPERTY.get(pname, ()), tuple(_f32(v) for v in values)

    def material(self, face, pname, params):
        """glMaterial outside glBegin/glEnd: a state change."""
        checked = self.check_material(face, pname, params)
        if checked is None:
            return
        faces, props, values = checked
        self._changed(materials=True)
        self.store_material(faces, props, values, pname)

    def store_color(self, face, pname, params):
        """material() of a color when GL_COLOR_MATERIAL is off and nothing
        waits to be drawn (State.material): its effect in fewer steps, a
        glMaterialfv per object being frequent.  False where material()
        must run (any other call, bad values: it reports them)."""
        kind = params.__class__
        if kind is not tuple and kind is not list:
            return False
        try:
            targets = _COLOR_TARGETS[face, pname]
            values = _S4_unpack(_S4_pack(*params))
        except struct.error:  # (not four values: the first four of more count)
            try:
                values = _S4_unpack(_S4_pack(*params[:4])) if len(params) > 4 else None
            except (struct.error, OverflowError, TypeError):
                return False
            if values is None:
                return False
        except (KeyError, OverflowError, TypeError):
            return False  # (not a color, unhashable arguments, fewer or bad values)
        if self.state.caps[GL_COLOR_MATERIAL]:
            return False
        materials = self.materials
        for f, p in targets:
            materials[f].props[p] = values
        self.material_serial += 2  # (as material(): _changed and store_material)
        return True

    def store_material(self, faces, props, values, pname=None):
        tracked = self.tracked()
        for f in faces:
            if pname == GL_COLOR_INDEXES:
                self.materials[f].color_indexes = values
            for p in props:
                # Mesa ignores glMaterial for what color material tracks.
                if (f, p) not in tracked:
                    self.materials[f].props[p] = values
        self.material_serial += 1

    def get_material(self, face, pname):
        if face not in (GL_FRONT, GL_BACK) or pname not in MATERIAL_PNAMES \
                or pname == GL_AMBIENT_AND_DIFFUSE:
            return self.state.error(GL_INVALID_ENUM)
        self.sync_color_material()
        m = self.materials[0 if face == GL_FRONT else 1]
        if pname == GL_COLOR_INDEXES:
            return m.color_indexes
        return m.props[PROPERTY[pname][0]]

    # -- glColorMaterial ------------------------------------------------------
    def color_material(self, face, mode):
        if face not in FACES or mode not in COLOR_MATERIAL_MODES:
            return self.state.error(GL_INVALID_ENUM)
        self.sync_color_material()  # what stops being tracked keeps the color
        self._changed()
        self.state.asm.copy_current()  # (FLUSH_CURRENT, as Mesa's glColorMaterial)
        self.color_material_face = int(face)
        self.color_material_mode = int(mode)
        self.sync_color_material()

    def material_inside(self, face, pname, params):
        """glMaterial between glBegin and glEnd: from the next vertex on.

        The change goes into the vertex stream (the batch carries the
        property per vertex, so strips and fans are not broken) and into the
        state, which is what glGetMaterial reports after glEnd.
        """
        checked = self.check_material(face, pname, params)
        if checked is None:
            return
        faces, props, values = checked
        tracked = self.tracked()
        asm = self.state.asm
        for f in faces:
            for p in props:
                if (f, p) not in tracked:
                    asm.material(f, p, values, self.materials[f].props[p])
        self.store_material(faces, props, values, pname)

    def shininess_is_zero(self, two_side, vertex_material):
        """Mesa's material_shininess_is_zero: no exponent on any face lit."""
        front = self.materials[0].props[SHININESS][0] == 0.0 and not vertex_material & (1 << 4)
        back = self.materials[1].props[SHININESS][0] == 0.0 and not vertex_material & (1 << 9)
        return front and (back or not two_side)

    # -- glPushAttrib(GL_LIGHTING_BIT) ------------------------------------------
    def snapshot(self):
        self.sync_color_material()
        return ([lt.copy() for lt in self.lights], [m.copy() for m in self.materials],
                self.model_ambient, self.local_viewer, self.two_side, self.color_control,
                self.color_material_face, self.color_material_mode)

    def restore(self, snap):
        self._changed()
        self.material_serial += 1
        (lights, materials, self.model_ambient, self.local_viewer, self.two_side,
         self.color_control, self.color_material_face, self.color_material_mode) = snap
        self.lights = [lt.copy() for lt in lights]
        self.materials = [m.copy() for m in materials]

