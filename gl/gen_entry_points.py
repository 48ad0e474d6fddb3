#!/usr/bin/env python3
"""gl/gen_entry_points.py — the GL entry-point table of libffraster-gl, generated from the system
headers at build time so that every prototype is exactly the header's.

In: <GL/gl.h> and <GL/glext.h>. Out: one C file with
  * a weak definition of every GL 1.0-1.5 entry point and of the ARB/EXT names that are aliases
    of one (or that programs written for OSMesa link against). An unimplemented one records
    GL_INVALID_OPERATION through ffr_gl_unimplemented(), with its arguments for
    FFRASTER_GL_DEBUG; ffraster's own strong definitions in gl/*.cpp replace the weak ones at
    link time;
  * alias names whose parameters equal their core function's forward to it;
  * the table OSMesaGetProcAddress() searches, with the stub's address beside the symbol's so that
    the library can tell at run time which names are implemented, and each entry point's
    parameter kinds (PARAM_KINDS below) for FFRASTER_GL_DEBUG's messages;
  * the name of every GLenum value the headers define (ENUM_NAMES below), sorted by value.
"""
import re
import sys

# glext.h sections whose names ffraster implements or aliases (checked to exist; gl.h holds GL
# 1.0-1.3, ARB_imaging and ARB_multitexture).
SECTIONS = [
    "GL_VERSION_1_4", "GL_VERSION_1_5",
    "GL_ARB_transpose_matrix", "GL_ARB_texture_compression", "GL_ARB_vertex_buffer_object",
    "GL_ARB_multisample", "GL_ARB_point_parameters", "GL_ARB_window_pos", "GL_ARB_occlusion_query",
    "GL_EXT_blend_color", "GL_EXT_blend_minmax", "GL_EXT_blend_func_separate",
    "GL_EXT_blend_equation_separate", "GL_EXT_secondary_color", "GL_EXT_fog_coord",
    "GL_EXT_texture_object", "GL_EXT_draw_range_elements", "GL_EXT_multi_draw_arrays",
    "GL_EXT_copy_texture", "GL_EXT_subtexture", "GL_EXT_point_parameters", "GL_EXT_polygon_offset",
    "GL_EXT_texture3D", "GL_EXT_provoking_vertex", "GL_MESA_window_pos", "GL_EXT_vertex_array",
]
SUFFIXES = ("ARB", "EXT", "ATI", "MESA")
PROTO = re.compile(r"GLAPI\s+([\w\s\*]+?)\s*\b(?:GLAPIENTRY|APIENTRY)\s+(gl\w+)\s*\(([^;]*?)\)\s*;", re.S)


def protos(text):
    out = []
    for m in PROTO.finditer(text):
        ret = " ".join(m.group(1).split())
        params = " ".join(m.group(3).split())
        out.append((m.group(2), ret, params))
    return out


def param_names(params):
    if params.strip() in ("", "void"):
        return []
    names = []
    for p in params.split(","):
        p = re.sub(r"\[[^\]]*\]", "", p).strip()
        m = re.search(r"(\w+)\s*$", p)
        if not m:
            raise SystemExit("unnamed parameter in '%s'" % params)
        names.append(m.group(1))
    return names


# Parameter types that differ between an alias and its core function only in a typedef's name.
SAME_TYPES = {"GLsizeiptrARB": "GLsizeiptr", "GLintptrARB": "GLintptr", "GLclampf": "GLfloat", "GLclampd": "GLdouble",
              "GLvoid": "void", "GLcharARB": "GLchar"}


def param_types(params):
    """The parameter list without names, typedef spellings unified and arrays as pointers."""
    if params.strip() in ("", "void"):
        return []
    out = []
    for p in params.split(","):
        array = "[" in p
        p = re.sub(r"\[[^\]]*\]", "", p).strip()
        p = re.sub(r"\w+\s*$", "", p).strip()  # the name
        words = [SAME_TYPES.get(w, w) for w in re.findall(r"\w+|\*", p)]
        if array:
            words.append("*")
        out.append(" ".join(words))
    return out


# How FFRASTER_GL_DEBUG prints a parameter, by the prototype's type: one letter per parameter.
#   e GLenum (by name)   b GLboolean (GL_TRUE / GL_FALSE)   i signed integer   u unsigned integer
#   f float (%.9g)   d double (%.17g)   p any pointer (%p)
#   C A K x  GLbitfield: buffer bits (glClear), attribute bits (glPushAttrib), client attribute bits
#            (glPushClientAttrib), or any other mask (hex)
# A type not listed stops the build: how an argument is printed is never guessed.
SCALAR_KINDS = {
    "GLenum": "e", "GLboolean": "b", "GLbitfield": "x",
    "GLbyte": "i", "GLshort": "i", "GLint": "i", "GLsizei": "i", "GLfixed": "i", "GLint64": "i", "GLint64EXT": "i",
    "GLintptr": "i", "GLintptrARB": "i", "GLsizeiptr": "i", "GLsizeiptrARB": "i", "GLvdpauSurfaceNV": "i",
    "GLubyte": "u", "GLushort": "u", "GLuint": "u", "GLuint64": "u", "GLuint64EXT": "u", "GLhalfNV": "u",
    "GLhandleARB": "u",
    "GLfloat": "f", "GLclampf": "f", "GLdouble": "d", "GLclampd": "d",
    "GLsync": "p", "GLeglImageOES": "p", "GLeglClientBufferEXT": "p",
    "GLDEBUGPROC": "p", "GLDEBUGPROCARB": "p", "GLDEBUGPROCAMD": "p",
}
# The masks whose bits have names, by entry point.
BITFIELD_KINDS = {"glClear": "C", "glBlitFramebuffer": "C", "glBlitFramebufferEXT": "C", "glPushAttrib": "A",
                  "glPushClientAttrib": "K"}
# How each kind is passed to ffr_gl_unimplemented() (entry_points.h's FFR_GL_ARG_* macros).
ARG_MACRO = {"e": "U", "b": "U", "x": "U", "C": "U", "A": "U", "K": "U", "i": "I", "u": "U", "f": "F", "d": "D", "p": "P"}


def param_kinds(name, params):
    if params.strip() in ("", "void"):
        return ""
    kinds = ""
    for p in params.split(","):
        pointer = "[" in p or "*" in p
        p = re.sub(r"\[[^\]]*\]", "", p).strip()
        p = re.sub(r"\w+\s*$", "", p).strip()  # the name
        words = [w for w in re.findall(r"\w+", p) if w not in ("const", "struct")]
        if pointer:
            kinds += "p"
            continue
        if len(words) != 1 or words[0] not in SCALAR_KINDS:
            raise SystemExit("%s: no parameter kind for '%s' (gen_entry_points.py SCALAR_KINDS)" % (name, p))
        k = SCALAR_KINDS[words[0]]
        kinds += BITFIELD_KINDS.get(name, "x") if k == "x" else k
    return kinds


# Enum names: every '#define GL_NAME 0x...' of gl.h, then glext.h, except the bitfield values
# (names ending in _BIT and the ALL_ATTRIB_BITS masks, which share values with enums: GL_COLOR_BUFFER_BIT
# is GL_LIGHT0). A value with several names is printed by the first core (unsuffixed) one in header
# order, else the first one; 0 and 1, which have dozens, as GL_NONE and GL_ONE.
VENDOR_SUFFIXES = ("ARB", "EXT", "NV", "NVX", "ATI", "AMD", "SGI", "SGIS", "SGIX", "IBM", "MESA", "MESAX", "APPLE", "OES", "KHR",
                   "INTEL", "3DFX", "HP", "PGI", "SUN", "SUNX", "OML", "INGR", "REND", "WIN", "S3", "GREMEDY", "OVR", "QCOM", "IMG",
                   "ANGLE", "ARM", "VIV", "DMP", "FJ", "NVIDIA")
DEFINE = re.compile(r"^#define\s+(GL_\w+)\s+(0x[0-9A-Fa-f]+)\s*$", re.M)


def enum_names(texts):
    names = {}
    for text in texts:
        for m in DEFINE.finditer(text):
            name, value = m.group(1), int(m.group(2), 16)
            if name.endswith("_BIT") or name.endswith("ALL_ATTRIB_BITS") or value > 0xFFFFFFFF:
                continue
            core = name.rsplit("_", 1)[-1] not in VENDOR_SUFFIXES
            if value not in names or (core and not names[value][1]):
                names[value] = (name, core)
    names[0] = ("GL_NONE", True)
    names[1] = ("GL_ONE", True)
    return sorted((v, n) for v, (n, core) in names.items())


def main():
    gl_h, glext_h, out_path = sys.argv[1:4]
    gl = open(gl_h).read()
    ext = open(glext_h).read()
    entries = []
    seen = set()
    for p in protos(gl):
        if p[0].startswith("glEGLImage"):
            continue
        if p[0] not in seen:
            seen.add(p[0])
            entries.append(p)
    for sec in SECTIONS:
        if not re.search(r"#ifndef %s\n#define %s 1\n" % (sec, sec), ext):
            raise SystemExit("section %s not found in %s" % (sec, glext_h))
    # Every other glext.h prototype too, as a link-only stub: libOSMesa exports the whole API, so a
    # program linking against it may name any of them (OSMesaGetProcAddress still says NULL).
    for p in protos(ext):
        if p[0] not in seen:
            seen.add(p[0])
            entries.append(p)
    by_name = {e[0]: e for e in entries}
    index = {e[0]: i for i, e in enumerate(entries)}

    w = []
    w.append("/* Generated by gl/gen_entry_points.py from %s and %s. Do not edit. */" % (gl_h, glext_h))
    w.append("#define GL_GLEXT_PROTOTYPES 1")
    w.append("#include <GL/gl.h>")
    w.append("#include <GL/glext.h>")
    w.append("#include <GL/osmesa.h>")
    w.append("#include <stddef.h>")
    w.append("#include \"gl/entry_points.h\"")
    w.append("")
    w.append("#pragma GCC diagnostic ignored \"-Wunused-parameter\"")
    w.append("#pragma GCC diagnostic ignored \"-Wcast-function-type\"")
    w.append("")
    bases = []
    for name, ret, params in entries:
        base = None
        for suf in SUFFIXES:
            if name.endswith(suf) and name[: -len(suf)] in by_name and param_types(by_name[name[: -len(suf)]][2]) == param_types(params):
                base = name[: -len(suf)]
        bases.append(base)
        decl_params = params if params.strip() else "void"
        if base:
            args = ", ".join(param_names(params))
            call = "%s(%s);" % (base, args)
            body = ("return " + call) if ret != "void" else call
        else:
            kinds = param_kinds(name, params)
            names = param_names(params)
            if kinds:
                macros = [ARG_MACRO[k] for k in kinds]
                for i, p in enumerate(params.split(",")):
                    if re.search(r"\bGLDEBUGPROC\w*\b", p):
                        macros[i] = "FP"  # a function pointer, converted through uintptr_t
                args = ", ".join("FFR_GL_ARG_%s(%s)" % (m, n) for m, n in zip(macros, names))
                body = "const struct ffr_gl_arg ffr_args_[] = {%s}; ffr_gl_unimplemented(\"%s\", %d, ffr_args_);" % (args, name, len(kinds))
            else:
                body = "ffr_gl_unimplemented(\"%s\", 0, NULL);" % name
            if ret != "void":
                body += " return (%s)0;" % ret
        w.append("static %s ffr_stub_%s(%s) { %s }" % (ret, name, decl_params, body))
        w.append("%s GLAPIENTRY %s(%s) __attribute__((weak, alias(\"ffr_stub_%s\")));" % (ret, name, decl_params, name))
    w.append("")
    w.append("const struct ffr_gl_entry ffr_gl_entries[] = {")
    for (name, ret, params), base in zip(entries, bases):
        w.append("  {\"%s\", (OSMESAproc)%s, (OSMESAproc)ffr_stub_%s, %d, \"%s\"}," %
                 (name, name, name, index[base] if base else -1, param_kinds(name, params)))
    w.append("};")
    w.append("const int ffr_gl_entry_count = %d;" % len(entries))
    w.append("")
    names = enum_names([gl, ext])
    w.append("const struct ffr_gl_enum_name ffr_gl_enum_names[] = {")
    for value, name in names:
        w.append("  {0x%04X, \"%s\"}," % (value, name))
    w.append("};")
    w.append("const int ffr_gl_enum_name_count = %d;" % len(names))
    open(out_path, "w").write("\n".join(w) + "\n")


main()
