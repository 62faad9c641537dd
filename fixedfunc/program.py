"""State key -> GLSL -> cached program.

The *key* says what changes the shape of the generated code and nothing
else: values (colors, matrices, sizes) travel as uniforms, so changing them
never compiles anything.  A draw's key is built in one place,
statekey.build_key (Mesa's make_state_key); keys are canonical: fields that
cannot matter in a state are zeroed by :func:`make_key`, so equivalent states
share a program (the approach of Mesa's ffvertex_prog.c).

GLSL comes from the chunks in ``shaders/`` (shipped as ``fixedfunc.shaders``):
a template per stage that is mostly ``#include <chunk>`` lines, preceded by
the stage's ``#define`` block generated from the key, one line per feature
(stage_defines).
"""
import os
import re
from collections import namedtuple
from importlib import resources
from pathlib import Path

from . import texture_program
from .errors import ShaderCompileError
from .vertexdata import ATTRIBUTES  # vertex attributes in packing order, with widths
from .constants import GL_FLOAT_MAT4 as _GL_FLOAT_MAT4, GL_LINE, GL_POINT

# flat: glShadeModel(GL_FLAT).  unfilled: 0, or GL_LINE / GL_POINT for a
# pass drawing polygons in that glPolygonMode (needs the geometry stage).
# points: the draw rasterizes points (snapped to the GL 1.x point grid).
# lighting: None with GL_LIGHTING off, else a LightingKey.
# palette: the draw's vertices use several matrix slots (see renderer.py);
# without it the vertex stage reads slot 0 and needs no per-vertex index.
# color_current: the draw's primary color is the current color, not a
# per-vertex attribute in Mesa's sense (see make_key); then it is not
# interpolated at all.
# phong: glShadeModel(GL_PHONG_WIN) with lighting: the lighting equation is
# evaluated per fragment (on the interpolated eye position, normal and
# per-vertex material) instead of per vertex; same code, other stage.
# texture: None without texturing, else a texture.TexturingKey: per unit up
# to the last enabled one its UnitKey (None where disabled), and the normal
# handling texgen needs without lighting (see texture.py, texture_program.py).
# The per-fragment and rasterization features of GL 2.1 chapters 3-4 each own
# one field, 0/None when off, registered in FEATURES below by their modules:
# fog (fog.py), alpha_test, clip_planes, raster (stipples, point sprites,
# smooth primitives...), color_sum (colorsum.py: GL_COLOR_SUM without lighting).
FEATURE_FIELDS = ("fog", "alpha_test", "clip_planes", "raster", "color_sum")
ProgramKey = namedtuple("ProgramKey",
                        "flat unfilled points lighting palette color_current phong texture "
                        + " ".join(FEATURE_FIELDS),
                        defaults=(None,) + (None,) * len(FEATURE_FIELDS))


class Feature:
    """What a feature module registers for its ProgramKey field (one of
    FEATURE_FIELDS), so that the key, the code and the uploads grow without
    a second pipeline: ``key(state, cls, renderer)`` the field's canonical
    value for a draw (None or 0 when the feature is off: shared programs);
    ``defines(value, key)`` its #define lines; ``attributes(value, key)``
    the vertex attributes it reads; ``upload(renderer, program, key)`` its
    uniforms (values only, never code); ``geometry(value, key)`` the chunk
    of a geometry stage it needs, or None (rasterization.py's line stipple);
    ``stages`` the stages its #define lines go to (default: all three; a
    line given as ``(line, stages)`` names its own, stage_defines)."""

    def __init__(self, field, key, defines, attributes=None, upload=None, geometry=None,
                 stages=()):
        assert field in FEATURE_FIELDS, field
        self.field, self.key, self.defines, self.stages = field, key, defines, tuple(stages)
        self.attributes = attributes or (lambda value, key: ())
        self.upload = upload or (lambda renderer, program, key: None)
        self.geometry = geometry or (lambda value, key: None)


FEATURES = {}  # field -> Feature


def register_feature(feature):
    FEATURES[feature.field] = feature

# lights: (GL light number, directional, spot, attenuated) per enabled light
# (the FF_LIGHTS* masks of lighting_pars.glsl's light loop).
# color_material / vertex_material: bitmasks of (face * 5 + property) taken
# from the current color / from per-vertex glMaterial calls.  normals: 0 as
# given, 1 GL_RESCALE_NORMAL, 2 GL_NORMALIZE.  shininess_zero: no specular
# exponent anywhere, so no half vector (Mesa's material_shininess_is_zero).
# object_space: the lights allow Mesa's lighting in object space (only
# directional lights, no spot, no local viewer, no separate specular: Mesa's
# _NeedEyeCoords is then false wherever the modelview is length-preserving,
# which each matrix slot says for itself, see uniforms._normal_uniform).
LightingKey = namedtuple("LightingKey", "lights local_viewer two_side separate_specular "
                                        "color_material vertex_material normals shininess_zero "
                                        "object_space", defaults=(0,))

MAX_MATRIX_SLOTS = 128
MAX_INSTANCE_SLOTS = 200  # (a list call's instances: renderer.draw_list)
MATERIAL_PROPERTIES = ("EMISSION", "AMBIENT", "DIFFUSE", "SPECULAR", "SHININESS")
_UNIFORM_MATERIAL = ("u_mat_emission[{f}]", "u_mat_ambient[{f}]", "u_mat_diffuse[{f}]",
                     "u_mat_specular[{f}]", "u_mat_shininess[{f}]")



def make_key(flat, unfilled=0, points=False, lighting=None, palette=False, color_current=False,
             phong=False, texture=None, **features):
    """The canonical key.

    ``color_current``: Mesa's fixed-function fragment program reads the
    primary color from the current color (a constant, clamped on the CPU)
    instead of interpolating it when the color is no *varying* input of the
    draw (ff_fragment_shader.c filter_fp_input_mask / get_gl_Color):
    lighting off, no color array enabled, and, in immediate mode, no color
    in vbo_exec's vertex format (glColor before glBegin, as
    vbo_exec_Begin's heuristic moves it to the current values).  The
    interpolated value of an equal color at every vertex can differ from it
    in the last bit under a perspective projection.  With lighting the
    color is always computed per vertex, so the field is zeroed.

    ``phong``: GL_PHONG_WIN is the shade model.  Only lighting differs
    between Phong and Gouraud shading (an unlit color is interpolated either
    way), so without lighting the field is zeroed and Phong draws share the
    smooth programs.
    """
    lit = lighting is not None
    if texture is not None and (lit or not texture_program.needs_eye(texture)):
        texture = texture._replace(normals=0)  # (lighting's FF_NORMALS serves, or none is needed)
    raster = features.get("raster")
    sprites = bool(raster) and ("point_sprite_unfilled" in raster
                                or "point_smooth_unfilled" in raster)  # (not snapped)
    return ProgramKey(int(bool(flat)), int(unfilled),
                      int(bool(points or (unfilled == GL_POINT and not sprites))),
                      lighting, 2 if palette == 2 else int(bool(palette)), int(bool(color_current) and not lit),
                      int(bool(phong) and lit and not flat), texture,
                      *(features.get(f) or None for f in FEATURE_FIELDS))


# Phong shading's varyings (the FFVertex block's ``phong`` array, see
# shaders/phong_vertex.glsl): eye position, normal, color, then the
# per-vertex material properties in index order.
PHONG_COLOR, PHONG_MATERIALS = 2, 3


def _vertex_materials(lighting):
    """The indices (face * 5 + property) of the per-vertex material attributes."""
    return [i for i in range(10) if lighting.vertex_material & (1 << i)]


def _material_source(face, prop, lighting, phong):
    """Where lighting reads a material property: a uniform, the color
    (GL_COLOR_MATERIAL) or a per-vertex attribute; under Phong shading the
    last two as the fragment stage receives them, interpolated."""
    index = face * 5 + prop
    bit = 1 << index
    if lighting.color_material & bit:
        return f"ff_in.phong[{PHONG_COLOR}]" if phong else "a_color"
    if lighting.vertex_material & bit:
        if phong:
            slot = PHONG_MATERIALS + _vertex_materials(lighting).index(index)
            name = f"ff_in.phong[{slot}]"
            if prop == 4:  # (interpolated: it may round past 128, ff_lit)
                return f"clamp({name}.x, -128.0, 128.0)"
        else:
            name = f"a_mat{index}"
        return name + (".x" if prop == 4 else "")
    return _UNIFORM_MATERIAL[prop].format(f=face)


VERTEX, GEOMETRY, FRAGMENT = "vertex", "geometry", "fragment"
STAGES = (VERTEX, GEOMETRY, FRAGMENT)
_TEXTURE_LAYOUT = ("#define FF_TEXCOORDS ", "#define FF_TEXCOORD_FLAT ", "#define FF_TEXSLOTS ")


def stage_defines(key):
    """The #define block of each stage for ``key``, {stage: text}: one line
    per feature that is on, in the stages that read it, as three.js gives
    each stage its own prefix (WebGLProgram's prefixVertex, prefixFragment).
    What the FFVertex block between the stages carries and what every stage
    tests (the shade model, the unfilled mode, two-sided lighting, Phong's
    varyings, the texture coordinates' layout, the features' lines) goes to
    all three; the lighting equation's lines go to the stage that evaluates
    it (the vertex stage, the fragment stage under Phong shading)."""
    entries = _define_lines(key)
    return {stage: "\n".join(line for line, stages in entries if stage in stages)
            for stage in STAGES}


def defines(key):
    """Every stage's lines for ``key``, each once (stage_defines)."""
    return "\n".join(line for line, _ in _define_lines(key))


def _define_lines(key):
    """[(line, stages)] for ``key``, in order."""
    entries = []

    def add(line, *stages):
        entries.append((line, stages or STAGES))

    if key.flat:
        add("#define FF_FLAT 1")
    if key.unfilled:
        add("#define FF_MODE_LINE 1")
        add("#define FF_MODE_POINT 2")
        add("#define FF_UNFILLED " + ("1" if key.unfilled == GL_LINE else "2"))
    if key.points:
        add("#define FF_POINTS 1")
    if key.palette:
        add("#define FF_PALETTE 1")
    if key.palette == 2:  # (instances, one slot each: renderer.draw_list)
        add("#define FF_INSTANCED 1")
    if key.color_current:
        add("#define FF_COLOR_CURRENT 1")
    lt = key.lighting
    if lt is not None:
        lit = FRAGMENT if key.phong else VERTEX  # (the stage evaluating the equation)
        add("#define FF_LIGHTING 1", VERTEX)
        add(f"#define FF_NORMALS {lt.normals}", VERTEX)
        if lt.two_side:
            add("#define FF_TWO_SIDE 1")
        if lt.separate_specular:
            add("#define FF_SEPARATE_SPECULAR 1")
        if lt.vertex_material:
            add("#define FF_VERTEX_MATERIAL 1", VERTEX)
        if key.phong:
            materials = _vertex_materials(lt)
            add("#define FF_PHONG 1")
            add(f"#define FF_PHONG_VARYINGS {PHONG_MATERIALS + len(materials)}")
            add("#define FF_PHONG_MATERIALS " + " ".join(
                f"ff_out.phong[{PHONG_MATERIALS + k}] = a_mat{i};"
                for k, i in enumerate(materials)), VERTEX)
        # The enabled lights and those directional, spots and attenuated, as
        # bit masks (lighting_pars.glsl ff_lighting): FF_LIGHTS is what says
        # that a stage evaluates the equation.
        for name, field in (("", None), ("_DIRECTIONAL", 1), ("_SPOT", 2), ("_ATTENUATED", 3)):
            mask = sum(1 << light[0] for light in lt.lights if field is None or light[field])
            add(f"#define FF_LIGHTS{name} 0x{mask:02x}", lit)
        if lt.local_viewer:
            add("#define FF_LOCAL_VIEWER 1", lit)
        if lt.shininess_zero:
            add("#define FF_SHININESS_ZERO 1", lit)
        if lt.object_space:  # (never under Phong: statekey.lighting_key)
            add("#define FF_OBJECT_SPACE 1", VERTEX)
            if not key.palette and not key.phong:  # (renderer._upload: u_light_object)
                add("#define FF_OBJECT_LIGHTS 1", VERTEX)
        for face, face_name in ((0, "FRONT"), (1, "BACK")):
            for prop, prop_name in enumerate(MATERIAL_PROPERTIES):
                add(f"#define FF_{face_name}_{prop_name} "
                    + _material_source(face, prop, lt, key.phong), lit)
        # (the ambient, diffuse and specular products formed on the CPU: the
        # properties read from uniforms, lighting_pars.glsl ff_product)
        add("#define FF_PRODUCTS " + ", ".join(
            "true" if _material_source(face, prop, lt, key.phong).startswith("u_mat")
            else "false" for face in (0, 1) for prop in (1, 2, 3)), lit)
        # (the scene colors formed on the CPU: emission and ambient from
        # uniforms, lighting_pars.glsl ff_scene_color)
        add("#define FF_SCENE_COLORS " + ", ".join(
            "true" if all(_material_source(face, prop, lt, key.phong).startswith("u_mat")
                          for prop in (0, 1)) else "false" for face in (0, 1)), lit)
    if key.texture is not None:
        if lt is None and texture_program.needs_eye(key.texture):
            add(f"#define FF_NORMALS {key.texture.normals}", VERTEX)
        # (the units' count, flat coordinates and slots shape the FFVertex
        # block; texgen and the environments are one stage's)
        for line in texture_program.vertex_defines(key.texture):
            add(line, *(() if line.startswith(_TEXTURE_LAYOUT) else (VERTEX,)))
        for line in texture_program.fragment_defines(key.texture)[1:]:
            add(line, FRAGMENT)
    for field, feature in FEATURES.items():
        value = getattr(key, field)
        if value:
            for line in feature.defines(value, key):
                if isinstance(line, tuple):
                    add(line[0], *line[1])
                else:
                    add(line, *feature.stages)
    return entries


def attributes(key):
    """The attributes a program for ``key`` reads, in packing order."""
    names = {"a_position", "a_color"}
    if key.palette == 1:
        names.add("a_slot")
    if key.unfilled:
        names.add("a_edge")
    if key.texture is not None:
        names.update(texture_program.inputs(key.texture))
        if texture_program.needs_eye(key.texture):
            names.add("a_normal")
    if key.lighting is not None:
        names.add("a_normal")
        for i in range(10):
            if key.lighting.vertex_material & (1 << i):
                names.add(f"a_mat{i}")
    for field, feature in FEATURES.items():
        value = getattr(key, field)
        if value:
            names.update(feature.attributes(value, key))
    return [(n, w) for n, w in ATTRIBUTES if n in names]


# --- chunks -------------------------------------------------------------

_INCLUDE = re.compile(r"^[ \t]*#include\s+<([\w.]+)>[ \t]*$", re.M)
_chunk_cache = {}
_chunk_files = {}  # name -> the text read from its file (a chunk replaced in the cache is not)


def package_data_dir(package, folder, probe):
    """The folder of one of fixedfunc's data packages (``fixedfunc.shaders``,
    ``fixedfunc.demos``): the source checkout's top-level ``folder`` when this
    fixedfunc runs from a checkout (pyproject.toml beside it), else the
    installed package's.  The checkout comes first: an editable install of
    another checkout would otherwise hand this one that checkout's files."""
    root = Path(__file__).resolve().parent.parent
    if (root / "pyproject.toml").is_file() and (root / folder / probe).is_file():
        return root / folder
    try:
        found = resources.files(package)
        if found.joinpath(probe).is_file():
            return found
    except ModuleNotFoundError:
        pass
    return root / folder


_shader_folder = []


def _shader_dir():
    """The chunks' folder, found once: each lookup resolves paths and stats
    files, and a first compose made 46 (2.4 ms of CPU for a lit program,
    1.3 ms with one lookup)."""
    if not _shader_folder:
        _shader_folder.append(package_data_dir("fixedfunc.shaders", "shaders", "common.glsl"))
    return _shader_folder[0]


def load_chunk(name):
    if name not in _chunk_cache:
        path = _shader_dir().joinpath(name + ".glsl")
        try:
            _chunk_cache[name] = _chunk_files[name] = path.read_text(encoding="utf-8")
        except FileNotFoundError:
            raise ShaderCompileError(f"no GLSL chunk named {name!r} in shaders/") from None
    return _chunk_cache[name]


def resolve_includes(name, _stack=()):
    """Expand ``#include <chunk>`` recursively, refusing cycles."""
    if name in _stack:
        chain = " -> ".join(_stack + (name,))
        raise ShaderCompileError(f"#include cycle in GLSL chunks: {chain}")
    text = load_chunk(name)

    def expand(match):
        child = match.group(1)
        try:
            return resolve_includes(child, _stack + (name,))
        except ShaderCompileError as exc:
            if str(exc).startswith("no GLSL chunk"):
                raise ShaderCompileError(f"{exc} (included from {name}.glsl)") from None
            raise

    return _INCLUDE.sub(expand, text)


# GLSL's `precise` for the stages that want exact arithmetic (FF_PRECISE).
PRECISE = ("#extension GL_ARB_gpu_shader5 : enable\n"
           "#ifdef GL_ARB_gpu_shader5\n#define FF_PRECISE precise\n#endif\n")


def compose(key, matrix_slots=1):
    """GLSL sources (vertex, geometry or None, fragment) for ``key``.

    ``matrix_slots`` is a property of the context (how many matrices one
    draw can use), not of the state, so it is not part of the key.
    """
    # Points compute where they land, the unfilled pass clips polygons and
    # the clip distances and the line stipple's pieces are formed as Mesa
    # does, with exact float arithmetic, and the vertex colors are clamped
    # as llvmpipe clamps (common.glsl ff_clamp_color): that needs GLSL's
    # `precise` (FF_PRECISE); where the extension is missing they still
    # compile, without the guarantee.
    feature_gs = None if key.unfilled else next(
        (chunk for field, f in FEATURES.items() if getattr(key, field)
         for chunk in (f.geometry(getattr(key, field), key),) if chunk), None)
    top = f"#version 330 core\n{PRECISE}#define FF_MATRIX_SLOTS {int(matrix_slots)}\n"
    head = {stage: top + lines + "\n" for stage, lines in stage_defines(key).items()}
    vs = head[VERTEX] + resolve_includes("ff_vertex")
    gs = None
    if key.unfilled:
        gs = head[GEOMETRY] + _texcoord_hooks(key) + resolve_includes("unfilled_geometry")
    elif feature_gs:
        gs = head[GEOMETRY] + resolve_includes(feature_gs)
    fs = head[FRAGMENT] + resolve_includes("ff_fragment")
    return vs, gs, fs


def _texcoord_hooks(key):
    """The unfilled pass handing texture coordinates (and the fog
    coordinate) on, through the hooks its geometry stage has for a user
    program's varyings: each emitted vertex takes its corner's, the clipper
    interpolates them as it does the colors (unfilled_clip.glsl ff_lerp)."""
    hooks = {"EMIT(i)": [], "CLIP_LOAD(i)": [], "CLIP_INTERP(dst, t, from, to)": [],
             "CLIP_COPY(dst, from)": [], "EMIT_CLIPPED(j)": []}
    lines = []
    if key.texture is not None:
        n = len(key.texture.units)
        loop = f"for (int ff_k = 0; ff_k < {n}; ++ff_k) "
        slot = " ff_out.tex_slot = ff_in[{}].tex_slot;" if key.texture.slots else ""
        lines.append(f"vec4 ff_clip_tex[2 * 16 * {n}];")
        hooks["EMIT(i)"].append("ff_out.texcoord = ff_in[i].texcoord;" + slot.format("i"))
        hooks["CLIP_LOAD(i)"].append(loop + f"ff_clip_tex[(i) * {n} + ff_k] = "
                                     "ff_in[i].texcoord[ff_k];")
        hooks["CLIP_INTERP(dst, t, from, to)"].append(
            loop + f"ff_clip_tex[(dst) * {n} + ff_k] = ff_lerp(t, ff_clip_tex[(from) * {n} + "
            f"ff_k], ff_clip_tex[(to) * {n} + ff_k]);")
        hooks["CLIP_COPY(dst, from)"].append(
            loop + f"ff_clip_tex[(dst) * {n} + ff_k] = ff_clip_tex[(from) * {n} + ff_k];")
        hooks["EMIT_CLIPPED(j)"].append(
            loop + f"ff_out.texcoord[ff_k] = ff_clip_tex[(j) * {n} + ff_k];" + slot.format("0"))
    if key.fog:  # (fog.py: the fog coordinate is interpolated as texture coordinates are)
        lines.append("vec4 ff_clip_fog[2 * 16];")
        hooks["EMIT(i)"].append("ff_out.fogcoord = ff_in[i].fogcoord;")
        hooks["CLIP_LOAD(i)"].append("ff_clip_fog[i] = vec4(ff_in[i].fogcoord);")
        hooks["CLIP_INTERP(dst, t, from, to)"].append(
            "ff_clip_fog[dst] = ff_lerp(t, ff_clip_fog[from], ff_clip_fog[to]);")
        hooks["CLIP_COPY(dst, from)"].append("ff_clip_fog[dst] = ff_clip_fog[from];")
        hooks["EMIT_CLIPPED(j)"].append("ff_out.fogcoord = ff_clip_fog[j].x;")
    if key.raster and "point_atten" in key.raster and key.unfilled == GL_POINT:
        # (the per-vertex point size: the clipper interpolates it as it does
        # the colors; unfilled_geometry.glsl sizes each point from it)
        lines.append("vec4 ff_clip_psize[2 * 16];")
        hooks["CLIP_LOAD(i)"].append("ff_clip_psize[i] = vec4(gl_in[i].gl_PointSize);")
        hooks["CLIP_INTERP(dst, t, from, to)"].append(
            "ff_clip_psize[dst] = ff_lerp(t, ff_clip_psize[from], ff_clip_psize[to]);")
        hooks["CLIP_COPY(dst, from)"].append("ff_clip_psize[dst] = ff_clip_psize[from];")
    if not lines:
        return ""
    lines.append("#define FF_USER_VARYINGS 1")
    lines += [f"#define FF_USER_{hook} " + " ".join(body) for hook, body in hooks.items()]
    return "\n".join(lines) + "\n"


def format_compile_error(message, sources, key):
    """The compiler's complaint with each failing line shown in context."""
    out = [f"fixedfunc generated GLSL that failed to build (key {key}):", message.strip()]
    # moderngl names the failing stage ("geometry_shader"); show only that one.
    named = [stage for stage in sources if f"{stage}_shader" in message]
    for stage, src in sources.items():
        if src is None or (named and stage not in named):
            continue
        lines = src.splitlines()
        # Mesa reports "0:LINE(COL): error"; other compilers "ERROR: 0:LINE:".
        for m in re.finditer(r"0[:(](\d+)[):(]", message):
            bad = int(m.group(1))
            if not 1 <= bad <= len(lines):
                continue
            out.append(f"--- {stage} shader, line {bad} ---")
            for n in range(max(1, bad - 6), min(len(lines), bad + 6) + 1):
                mark = ">" if n == bad else " "
                out.append(f"{mark}{n:4d}: {lines[n - 1]}")
    return "\n".join(out)


class ProgramBase:
    """What the renderer feeds a compiled program through: ``uniforms``
    (name -> (uniform, bytes it takes)), ``uploaded`` (name -> serial last
    written), ``written`` (name -> those bytes), ``vaos`` and ``mgl``;
    shared by the generated programs and the variants of a user's GLSL
    program (glsl.Variant)."""

    uploads = 0  # uniform writes made (ctx.stats)
    binary = None  # (format, bytes) where loaded from the disk cache (programcache.py)
    raw = None  # rawgl.RawGL: mat4 arrays written only as far as a draw needs (set)
    redundant = 0  # writes skipped: a new serial, but the bytes it last wrote

    def set(self, name, serial, data):
        """Write uniform ``name`` unless ``serial`` says it already holds it,
        or it holds ``data`` already (a value set again, another material's
        unchanged properties: no write, counted in ``redundant``)."""
        if self.uploaded.get(name) != serial:
            self.uploaded[name] = serial
            entry = self.uniforms.get(name)
            if entry is not None:
                if self.written.get(name) == data:
                    self.redundant += 1
                    return
                self.written[name] = data
                size = entry[1]
                # Arrays come as long as the draw needs; the program may have
                # kept more (or fewer) elements than that.
                if len(data) >= size:
                    entry[0].write(data[:size])
                elif self.raw is not None and entry[0].gl_type == _GL_FLOAT_MAT4:
                    # (the slots a draw reads: the rest keep what they held)
                    self.raw.glProgramUniformMatrix4fv(self.mgl.glo, entry[0].location,
                                                       len(data) // 64, 0, data)
                else:
                    entry[0].write(data + bytes(size - len(data)))
                self.uploads += 1

    def relink(self, raw):
        """Link the program object again, for a smooth line drawn out of its
        geometry stage after an earlier one (the renderer's ``smooth_drawn``
        flag): llvmpipe (Mesa 22.3) keeps the geometry stage's compiled
        variant from the first draw, laid out without the aaline stage's
        coverage attribute that every later smooth draw adds (README, Lines).
        A new link gives the driver new shader objects; it keeps the
        locations and clears the uniforms, so everything is uploaded again."""
        if self.binary is not None:  # (its stand-in's shader is attached: programcache.py)
            fmt, data = self.binary
            raw.glProgramBinary(self.mgl.glo, fmt, data, len(data))
        else:
            raw.glLinkProgram(self.mgl.glo)
        self.uploaded.clear()
        self.written.clear()
        self._relinked()

    def _relinked(self):
        """Reset what a link clears and the upload serials do not cover."""

    def release(self):
        for vao in self.vaos.values():
            vao.release()
        self.mgl.release()


class Program(ProgramBase):
    """A compiled program and what the renderer needs to feed it."""

    def __init__(self, mgl, key, matrix_slots, varyings=None, disk=None):
        """``varyings``: the vertex stage alone, its outputs of those names
        captured by transform feedback (feedback.py).  ``disk``: the
        on-disk cache (programcache.DiskCache) to load it from or save it to."""
        entry = disk.entry(key, matrix_slots) if disk is not None and not varyings else None
        loaded = disk.load(entry) if entry is not None else None
        if loaded is not None:
            self.mgl, has_geometry, self.binary = loaded
        else:
            vs, gs, fs = compose(key, matrix_slots)
            try:
                if varyings:
                    self.mgl = mgl.program(vertex_shader=vs, varyings=varyings)
                else:
                    self.mgl = mgl.program(vertex_shader=vs, geometry_shader=gs,
                                           fragment_shader=fs)
            except Exception as exc:  # moderngl raises a plain Error
                sources = {"vertex": vs, "geometry": gs, "fragment": fs}
                raise ShaderCompileError(format_compile_error(str(exc), sources, key)) from None
            has_geometry = gs is not None and not varyings
        self.key = key
        self.attributes = attributes(key)
        # Locations of the attributes the linker kept (for constant values).
        self.locations = {name: self.mgl[name].location for name, _ in self.attributes
                          if name in self.mgl}
        # name -> (uniform, bytes it takes).  The linker keeps an array only
        # up to its highest used element, so the size comes from GL.
        self.uniforms = {}
        for name in self.mgl:
            if name.startswith("u_"):
                u = self.mgl[name]
                self.uniforms[name.split("[")[0]] = (u, 4 * u.dimension * u.array_length)
        self.uploaded = {}  # uniform name -> serial/value last written
        self.written = {}  # uniform name -> the bytes last written
        self.vaos = {}
        self.has_geometry = has_geometry
        self.smooth_drawn = False  # (see ProgramBase.relink)
        self._relinked()
        if entry is not None and loaded is None:
            disk.store(entry, self.mgl, has_geometry)

    def _relinked(self):
        for name in self.mgl:  # each unit's sampler reads the texture unit of its number
            if name.startswith("u_sampler"):
                self.mgl[name].value = int(name[9:])
            elif name.startswith("u_tslot"):  # (texture slots: core units 16 ..)
                from .texture import SLOT_UNIT0, TEXTURE_SLOTS
                self.mgl[name].value = list(range(SLOT_UNIT0, SLOT_UNIT0 + TEXTURE_SLOTS))


class ProgramCache:
    """Programs by key, with a last-hit fast path and visible counters."""

    def __init__(self, mgl, raw=None):
        self._mgl = mgl
        self.raw = raw
        # Matrices one draw can carry (see renderer.matrix_slot): as many as
        # the vertex stage's uniform space allows, keeping room for the rest.
        # Three mat4 per slot when lighting (MVP, modelview, normal matrix).
        components = mgl.info.get("GL_MAX_VERTEX_UNIFORM_COMPONENTS", 1024)
        self.matrix_slots = max(1, min(MAX_MATRIX_SLOTS, (components - 1024) // 48))
        # The instances of one instanced list draw (palette 2): more, their
        # programs' own (immediate-mode batches draw a little slower with
        # longer arrays).  At most 76 components a slot: four mat4 (MVP,
        # modelview, normal matrix, fog's modelview), u_fog_eye_z,
        # u_point_eye_z and u_slot_texture (a vec4's room each); the 1024
        # kept for the rest leave the margin (200 on llvmpipe: 400 list
        # calls in a row draw in two draws).
        self.instance_slots = max(self.matrix_slots,
                                  min(MAX_INSTANCE_SLOTS, (components - 1024) // 76))
        self._programs = {}
        self._last_key = None
        self._last = None
        self.hits = 0
        self.compiles = 0  # (programs built: compiled, or loaded from the disk cache)
        self.disk = None  # (the on-disk cache, where FIXEDFUNC_PROGRAM_CACHE is set)
        if raw is not None and os.environ.get("FIXEDFUNC_PROGRAM_CACHE"):
            from .programcache import DiskCache, cache_dir
            self.disk = DiskCache(mgl, raw, cache_dir())

    def get(self, key):
        if key == self._last_key:
            self.hits += 1
            return self._last
        program = self._programs.get(key)
        if program is None:
            program = Program(self._mgl, key,
                              self.instance_slots if key.palette == 2 else self.matrix_slots,
                              disk=self.disk if self.disk is not None and self.disk.enabled
                              else None)
            program.raw = self.raw
            self.compiles += 1
            self._programs[key] = program
        else:
            self.hits += 1
        self._last_key, self._last = key, program
        return program

    def __len__(self):
        return len(self._programs)

    def keys(self):
        return list(self._programs)

    def values(self):
        return list(self._programs.values())

    def release(self):
        for program in self._programs.values():
            program.release()
        self._programs.clear()
        self._last_key = self._last = None
