"""Regenerate fixedfunc/_enums.py, the GL enum table fixedfunc.gl exports.

The values are the Khronos registry's (gl.xml) for OpenGL 1.0 through 2.1, as
PyOpenGL carries them in OpenGL.raw.GL.VERSION.GL_1_0 ... GL_2_1, plus the few
extension enums fixedfunc implements.  Run from the repository root:

    python tools/gen_enums.py > fixedfunc/_enums.py
"""
import importlib

VERSIONS = ["1_0", "1_1", "1_2", "1_3", "1_4", "1_5", "2_0", "2_1"]
EXTRA = {
    # GL_WIN_phong_shading
    "GL_PHONG_WIN": 0x80EA,
    "GL_PHONG_HINT_WIN": 0x80EB,
    # Compressed texture formats of GL 3.0 (RGTC) and 4.2 (BPTC) that OpenGL.GL
    # names and glCompressedTexImage2D takes (texture.COMPRESSED)
    "GL_COMPRESSED_RED_RGTC1": 0x8DBB,
    "GL_COMPRESSED_SIGNED_RED_RGTC1": 0x8DBC,
    "GL_COMPRESSED_RG_RGTC2": 0x8DBD,
    "GL_COMPRESSED_SIGNED_RG_RGTC2": 0x8DBE,
    "GL_COMPRESSED_RGBA_BPTC_UNORM": 0x8E8C,
    "GL_COMPRESSED_SRGB_ALPHA_BPTC_UNORM": 0x8E8D,
    "GL_COMPRESSED_RGB_BPTC_SIGNED_FLOAT": 0x8E8E,
    "GL_COMPRESSED_RGB_BPTC_UNSIGNED_FLOAT": 0x8E8F,
    # GL 3.0's packed depth-stencil names legacy code uses with the pixel and
    # texture calls (pixelrect.py, pixels.py)
    "GL_DEPTH_STENCIL": 0x84F9,
    "GL_UNSIGNED_INT_24_8": 0x84FA,
    "GL_DEPTH24_STENCIL8": 0x88F0,
    "GL_TEXTURE_STENCIL_SIZE": 0x88F1,
    "GL_DEPTH32F_STENCIL8": 0x8CAD,
    "GL_FLOAT_32_UNSIGNED_INT_24_8_REV": 0x8DAD,
}


# GL 3+ and extension enums fixedfunc itself uses (raw GL calls on the core
# context beneath, formats and pnames the GL 2.1 calls take): constants.py binds
# them beside the table above, but they are not PyOpenGL's GL 2.1 names, so
# fixedfunc.gl does not export them and enum_name does not read them.  Values
# from OpenGL.GL, else from the PyOpenGL module named.
INTERNAL = """
GL_ABGR_EXT GL_ALPHA16F_ARB GL_ALPHA32F_ARB GL_ALPHA_INTEGER GL_BGRA_INTEGER
GL_BGR_INTEGER GL_BLUE_INTEGER GL_CLIP_DISTANCE0 GL_CLIP_DISTANCE1 GL_CLIP_DISTANCE2
GL_CLIP_DISTANCE3 GL_CLIP_DISTANCE4 GL_CLIP_DISTANCE5 GL_CLIP_DISTANCE6
GL_CLIP_DISTANCE7 GL_COLOR_ATTACHMENT0 GL_COLOR_ATTACHMENT1
GL_COMPRESSED_LUMINANCE_ALPHA_LATC2_EXT GL_COMPRESSED_LUMINANCE_LATC1_EXT
GL_COMPRESSED_R11_EAC GL_COMPRESSED_RED GL_COMPRESSED_RG GL_COMPRESSED_RG11_EAC
GL_COMPRESSED_RGB8_ETC2 GL_COMPRESSED_RGB8_PUNCHTHROUGH_ALPHA1_ETC2
GL_COMPRESSED_RGBA8_ETC2_EAC GL_COMPRESSED_RGBA_ASTC_4x4_KHR
GL_COMPRESSED_RGBA_FXT1_3DFX GL_COMPRESSED_RGBA_S3TC_DXT1_EXT
GL_COMPRESSED_RGBA_S3TC_DXT3_EXT GL_COMPRESSED_RGBA_S3TC_DXT5_EXT
GL_COMPRESSED_RGB_FXT1_3DFX GL_COMPRESSED_RGB_S3TC_DXT1_EXT
GL_COMPRESSED_SIGNED_R11_EAC GL_COMPRESSED_SIGNED_RG11_EAC
GL_COMPRESSED_SRGB8_ALPHA8_ASTC_12x12_KHR GL_COMPRESSED_SRGB8_ALPHA8_ASTC_4x4_KHR
GL_COMPRESSED_SRGB8_ALPHA8_ETC2_EAC GL_COMPRESSED_SRGB8_ETC2
GL_COMPRESSED_SRGB8_PUNCHTHROUGH_ALPHA1_ETC2 GL_DEPTH_COMPONENT32F
GL_DEPTH_STENCIL_ATTACHMENT GL_DRAW_FRAMEBUFFER GL_EYE_PLANE_ABSOLUTE_NV
GL_EYE_RADIAL_NV GL_FOG_DISTANCE_MODE_NV GL_FRAGMENT_SHADER_ARB GL_FRAMEBUFFER
GL_GREEN_INTEGER GL_HALF_FLOAT_OES GL_INTENSITY16F_ARB GL_INTENSITY32F_ARB
GL_INVALID_FRAMEBUFFER_OPERATION GL_LUMINANCE16F_ARB GL_LUMINANCE32F_ARB
GL_LUMINANCE_ALPHA16F_ARB GL_LUMINANCE_ALPHA32F_ARB GL_LUMINANCE_ALPHA_INTEGER_EXT
GL_MIRROR_CLAMP_EXT GL_NEGATIVE_ONE_TO_ONE GL_NUM_PROGRAM_BINARY_FORMATS
GL_OBJECT_ACTIVE_UNIFORMS_ARB GL_OBJECT_ACTIVE_UNIFORM_MAX_LENGTH_ARB
GL_OBJECT_ATTACHED_OBJECTS_ARB GL_OBJECT_COMPILE_STATUS_ARB GL_OBJECT_DELETE_STATUS_ARB
GL_OBJECT_INFO_LOG_LENGTH_ARB GL_OBJECT_LINK_STATUS_ARB
GL_OBJECT_SHADER_SOURCE_LENGTH_ARB GL_OBJECT_SUBTYPE_ARB GL_OBJECT_TYPE_ARB
GL_OBJECT_VALIDATE_STATUS_ARB GL_PRIMITIVE_RESTART GL_PROGRAM_BINARY_FORMATS
GL_PROGRAM_BINARY_LENGTH GL_PROGRAM_OBJECT_ARB GL_PROGRAM_POINT_SIZE GL_R16 GL_R16F
GL_R32F GL_R8 GL_READ_FRAMEBUFFER GL_RED_INTEGER GL_RENDERBUFFER GL_REPLACE_EXT GL_RG
GL_RG16 GL_RG16F GL_RG32F GL_RG8 GL_RGB16F GL_RGB16I GL_RGB16UI GL_RGB32F GL_RGB32I
GL_RGB32UI GL_RGB565 GL_RGB8I GL_RGB8UI GL_RGB9_E5 GL_RGBA16F GL_RGBA16I GL_RGBA16UI
GL_RGBA16_SNORM GL_RGBA32F GL_RGBA32I GL_RGBA32UI GL_RGBA8I GL_RGBA8UI GL_RGBA8_SNORM
GL_RGBA_INTEGER GL_RGB_INTEGER GL_RG_INTEGER GL_SHADER_OBJECT_ARB GL_SR8_EXT
GL_SRG8_EXT GL_TEXTURE_CUBE_MAP_SEAMLESS GL_TEXTURE_SWIZZLE_RGBA
GL_UNSIGNED_INT_10F_11F_11F_REV GL_UNSIGNED_INT_5_9_9_9_REV
GL_VERTEX_ATTRIB_ARRAY_DIVISOR GL_VERTEX_ATTRIB_ARRAY_INTEGER
GL_VERTEX_ATTRIB_ARRAY_LONG GL_VERTEX_ATTRIB_BINDING GL_VERTEX_ATTRIB_RELATIVE_OFFSET
GL_VERTEX_SHADER_ARB
""".split()
INTERNAL_MODULES = {
    "GL_FRAGMENT_SHADER_ARB": "OpenGL.raw.GL.ARB.fragment_shader",
    "GL_OBJECT_ACTIVE_UNIFORMS_ARB": "OpenGL.raw.GL.ARB.shader_objects",
    "GL_OBJECT_ACTIVE_UNIFORM_MAX_LENGTH_ARB": "OpenGL.raw.GL.ARB.shader_objects",
    "GL_OBJECT_ATTACHED_OBJECTS_ARB": "OpenGL.raw.GL.ARB.shader_objects",
    "GL_OBJECT_COMPILE_STATUS_ARB": "OpenGL.raw.GL.ARB.shader_objects",
    "GL_OBJECT_DELETE_STATUS_ARB": "OpenGL.raw.GL.ARB.shader_objects",
    "GL_OBJECT_INFO_LOG_LENGTH_ARB": "OpenGL.raw.GL.ARB.shader_objects",
    "GL_OBJECT_LINK_STATUS_ARB": "OpenGL.raw.GL.ARB.shader_objects",
    "GL_OBJECT_SHADER_SOURCE_LENGTH_ARB": "OpenGL.raw.GL.ARB.shader_objects",
    "GL_OBJECT_SUBTYPE_ARB": "OpenGL.raw.GL.ARB.shader_objects",
    "GL_OBJECT_TYPE_ARB": "OpenGL.raw.GL.ARB.shader_objects",
    "GL_OBJECT_VALIDATE_STATUS_ARB": "OpenGL.raw.GL.ARB.shader_objects",
    "GL_PROGRAM_OBJECT_ARB": "OpenGL.raw.GL.ARB.shader_objects",
    "GL_SHADER_OBJECT_ARB": "OpenGL.raw.GL.ARB.shader_objects",
    "GL_ALPHA16F_ARB": "OpenGL.raw.GL.ARB.texture_float",
    "GL_ALPHA32F_ARB": "OpenGL.raw.GL.ARB.texture_float",
    "GL_INTENSITY16F_ARB": "OpenGL.raw.GL.ARB.texture_float",
    "GL_INTENSITY32F_ARB": "OpenGL.raw.GL.ARB.texture_float",
    "GL_LUMINANCE16F_ARB": "OpenGL.raw.GL.ARB.texture_float",
    "GL_LUMINANCE32F_ARB": "OpenGL.raw.GL.ARB.texture_float",
    "GL_LUMINANCE_ALPHA16F_ARB": "OpenGL.raw.GL.ARB.texture_float",
    "GL_LUMINANCE_ALPHA32F_ARB": "OpenGL.raw.GL.ARB.texture_float",
    "GL_VERTEX_SHADER_ARB": "OpenGL.raw.GL.ARB.vertex_shader",
    "GL_COMPRESSED_RGBA_FXT1_3DFX": "OpenGL.raw.GL.DFX.texture_compression_FXT1",
    "GL_COMPRESSED_RGB_FXT1_3DFX": "OpenGL.raw.GL.DFX.texture_compression_FXT1",
    "GL_ABGR_EXT": "OpenGL.raw.GL.EXT.abgr",
    "GL_REPLACE_EXT": "OpenGL.raw.GL.EXT.texture",
    "GL_COMPRESSED_LUMINANCE_ALPHA_LATC2_EXT": "OpenGL.raw.GL.EXT.texture_compression_latc",
    "GL_COMPRESSED_LUMINANCE_LATC1_EXT": "OpenGL.raw.GL.EXT.texture_compression_latc",
    "GL_COMPRESSED_RGBA_S3TC_DXT1_EXT": "OpenGL.raw.GL.EXT.texture_compression_s3tc",
    "GL_COMPRESSED_RGBA_S3TC_DXT3_EXT": "OpenGL.raw.GL.EXT.texture_compression_s3tc",
    "GL_COMPRESSED_RGBA_S3TC_DXT5_EXT": "OpenGL.raw.GL.EXT.texture_compression_s3tc",
    "GL_COMPRESSED_RGB_S3TC_DXT1_EXT": "OpenGL.raw.GL.EXT.texture_compression_s3tc",
    "GL_LUMINANCE_ALPHA_INTEGER_EXT": "OpenGL.raw.GL.EXT.texture_integer",
    "GL_MIRROR_CLAMP_EXT": "OpenGL.raw.GL.EXT.texture_mirror_clamp",
    "GL_SR8_EXT": "OpenGL.raw.GL.EXT.texture_sRGB_R8",
    "GL_SRG8_EXT": "OpenGL.raw.GL.EXT.texture_sRGB_RG8",
    "GL_COMPRESSED_RGBA_ASTC_4x4_KHR": "OpenGL.raw.GL.KHR.texture_compression_astc_ldr",
    "GL_COMPRESSED_SRGB8_ALPHA8_ASTC_12x12_KHR": "OpenGL.raw.GL.KHR.texture_compression_astc_ldr",
    "GL_COMPRESSED_SRGB8_ALPHA8_ASTC_4x4_KHR": "OpenGL.raw.GL.KHR.texture_compression_astc_ldr",
    "GL_EYE_PLANE_ABSOLUTE_NV": "OpenGL.raw.GL.NV.fog_distance",
    "GL_EYE_RADIAL_NV": "OpenGL.raw.GL.NV.fog_distance",
    "GL_FOG_DISTANCE_MODE_NV": "OpenGL.raw.GL.NV.fog_distance",
    "GL_HALF_FLOAT_OES": "OpenGL.raw.GLES2.OES.texture_half_float",
}


def internal_values():
    gl = importlib.import_module("OpenGL.GL")
    values = {}
    for name in INTERNAL:
        mod = importlib.import_module(INTERNAL_MODULES[name]) if name in INTERNAL_MODULES else gl
        values[name] = int(getattr(mod, name))
    return values


def main():
    table = {}
    for v in VERSIONS:
        mod = importlib.import_module("OpenGL.raw.GL.VERSION.GL_" + v)
        for name in dir(mod):
            value = getattr(mod, name)
            if name.startswith("GL_") and not name.startswith("GL_VERSION_") and isinstance(value, int):
                table[name] = int(value)
    # ARB_imaging's enums (its functions are null functions, as on Mesa 22.3:
    # absentgl.py); GL 1.2's own imaging names are in GL_1_2 already
    mod = importlib.import_module("OpenGL.raw.GL.ARB.imaging")
    for name in dir(mod):
        value = getattr(mod, name)
        if name.startswith("GL_") and isinstance(value, int):
            table.setdefault(name, int(value))
    table.update(EXTRA)
    print('"""GL enum table: Khronos gl.xml values for OpenGL 1.0-2.1 plus')
    print("ARB_imaging's, GL_WIN_phong_shading, the RGTC/BPTC compressed formats and GL 3.0's")
    print("depth-stencil names (ENUMS: what fixedfunc.gl exports), then the GL 3+ and")
    print("extension names fixedfunc uses internally (INTERNAL).  Generated by")
    print("tools/gen_enums.py; do not edit.\"\"\"")
    print()
    print("ENUMS = (")
    for name in sorted(table):
        print(f"    ({name!r}, 0x{table[name]:04X}),")
    print(")")
    print()
    print("# GL 3+ and extension names fixedfunc uses internally (not exported by fixedfunc.gl)")
    print("INTERNAL = (")
    internal = internal_values()
    assert not set(internal) & set(table), set(internal) & set(table)
    for name in sorted(internal):
        print(f"    ({name!r}, 0x{internal[name]:04X}),")
    print(")")


if __name__ == "__main__":
    main()
