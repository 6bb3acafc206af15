#!/usr/bin/env python3
"""Generate softgl's C headers and Rust GL tables from the Khronos registry (gl.xml).

Run from the repository root:  python3 tools/gen_gl.py [--registry PATH] [--osmesa-list PATH]

Writes (all output is deterministic: same inputs give byte-identical files):
  include/GL/gl.h          GL 1.0-1.5 (compatibility) + GL_ARB_imaging, Mesa-compatible layout
  include/GL/glext.h       everything for api "gl" beyond 1.5: GL 2.0-4.6 and all "gl" extensions
  include/GL/osmesa.h      the OSMesa API we implement (from shared/osmesa-functions.txt)
  src/gl/enums.rs          GL 1.0-1.5 + ARB_imaging enum constants for Rust
  src/capi/attrib_gen.rs   C entry points of the glVertex/glColor/glNormal/glTexCoord variants

Only the Python standard library is used.
"""
import argparse
import hashlib
import os
import re
import sys
import xml.etree.ElementTree as ET

REPO = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
DEFAULT_REGISTRY = os.path.join(REPO, "..", "shared", "khronos", "gl.xml")
DEFAULT_OSMESA = os.path.join(REPO, "..", "shared", "osmesa-functions.txt")

GL1X_FEATURES = ["GL_VERSION_1_0", "GL_VERSION_1_1", "GL_VERSION_1_2", "GL_VERSION_1_3",
                 "GL_VERSION_1_4", "GL_VERSION_1_5"]
IMAGING = "GL_ARB_imaging"

# gl.xml carries no GL_GLEXT_VERSION; Khronos stamps glext.h with the date the headers were
# regenerated from that XML.  Map the registry file's sha256 to the value of the glext.h
# Khronos generated from the very same gl.xml (KhronosGroup/OpenGL-Registry commit d2fe207,
# whose xml/gl.xml has this hash and whose api/GL/glext.h says 20240721).  Another registry
# copy needs --glext-version.
KNOWN_GLEXT_VERSIONS = {
    "5f6729a142ec29f58967381b9efd4bd41ba90749a0f8bffb52bf457d54263461": "20240721",
}

# Types our gl.h defines itself (GL 1.0-1.5 plus GLchar); glext.h must not typedef them again
# (a repeated typedef is an error in C89/C99).
GL_H_TYPES = [
    ("GLenum", "unsigned int"), ("GLboolean", "unsigned char"), ("GLbitfield", "unsigned int"),
    ("GLvoid", "void"), ("GLbyte", "signed char"), ("GLshort", "short"), ("GLint", "int"),
    ("GLubyte", "unsigned char"), ("GLushort", "unsigned short"), ("GLuint", "unsigned int"),
    ("GLsizei", "int"), ("GLfloat", "float"), ("GLclampf", "float"), ("GLdouble", "double"),
    ("GLclampd", "double"), ("GLchar", "char"), ("GLintptr", "ptrdiff_t"),
    ("GLsizeiptr", "ptrdiff_t"),
]

# khrplatform.h types the registry refers to, mapped to plain C so that our headers need no
# <KHR/khrplatform.h>.  The 64-bit ones use helper typedefs defined in glext.h's preamble.
KHRONOS_TYPES = {
    "khronos_int8_t": "signed char", "khronos_uint8_t": "unsigned char",
    "khronos_int16_t": "short", "khronos_uint16_t": "unsigned short",
    "khronos_int32_t": "int", "khronos_uint32_t": "unsigned int",
    "khronos_float_t": "float", "khronos_intptr_t": "ptrdiff_t", "khronos_ssize_t": "ptrdiff_t",
    "khronos_int64_t": "softgl_int64_t", "khronos_uint64_t": "softgl_uint64_t",
}


def norm_ws(s):
    return re.sub(r"\s+", " ", s).strip()


def c_text(elem):
    """C text of a <proto>/<param>: inner text with whitespace normalised, 'T *p' spacing."""
    s = norm_ws("".join(elem.itertext()))
    s = re.sub(r"\s*\*\s*", " *", s)
    s = re.sub(r"\*\s+\*", "**", s)
    s = s.replace("* const", "*const")
    return norm_ws(s)


class Command:
    def __init__(self, elem):
        proto = elem.find("proto")
        self.name = proto.find("name").text
        full = norm_ws("".join(proto.itertext()))
        self.ret = c_text_str(full[: len(full) - len(self.name)]) or "void"
        self.params = []          # [(c_text, name, ptype or None, len attr or None)]
        for p in elem.findall("param"):
            pt = p.find("ptype")
            self.params.append((c_text(p), p.find("name").text,
                                pt.text if pt is not None else None, p.get("len")))
        a = elem.find("alias")
        self.alias = a.get("name") if a is not None else None

    def param_list(self):
        return ", ".join(p[0] for p in self.params) if self.params else "void"

    def ret_decl(self):
        """Return type followed by the right separator for 'ret<sep>name' in C."""
        return self.ret if self.ret.endswith("*") else self.ret + " "


def c_text_str(s):
    s = re.sub(r"\s*\*\s*", " *", s)
    s = re.sub(r"\*\s+\*", "**", s)
    return norm_ws(s)


class Registry:
    """The parts of gl.xml we need, for api "gl", compatibility profile."""

    def __init__(self, path):
        self.path = path
        self.root = ET.parse(path).getroot()
        self.commands = {}
        for cmd in self.root.iter("command"):
            if cmd.find("proto") is not None:
                c = Command(cmd)
                self.commands[c.name] = c
        # name -> (value, C suffix); an entry for another api (gles1/gles2) never wins.
        self.enums = {}
        for enums in self.root.findall("enums"):
            for e in enums.findall("enum"):
                if e.get("api") not in (None, "gl"):
                    continue
                name = e.get("name")
                if name in self.enums and e.get("api") is None:
                    continue
                self.enums[name] = (e.get("value"), e.get("type") or "")
        # types: name -> C text (with <apientry/> as APIENTRY); kept in registry order
        self.types = []
        for t in self.root.find("types").findall("type"):
            name = t.get("name") or (t.find("name").text if t.find("name") is not None else None)
            if t.get("api") not in (None, "gl") or name in (None, "khrplatform"):
                continue
            text = ""
            if t.text:
                text += t.text
            for ch in t:
                text += ("APIENTRY " if ch.tag == "apientry" else (ch.text or "")) + (ch.tail or "")
            self.types.append((name, text.strip()))
        self.features = [f for f in self.root.findall("feature") if f.get("api") == "gl"]
        self.extensions = [x for x in self.root.iter("extension")
                           if "gl" in (x.get("supported") or "").split("|")]

    @staticmethod
    def requires(elem):
        """(commands, enums, types) an element requires for gl/compatibility, in order.

        <remove> blocks only exist for the core profile, so compatibility keeps everything."""
        cmds, enums, types = [], [], []
        for req in elem.findall("require"):
            if req.get("api") not in (None, "gl") or req.get("profile") not in (None, "compatibility"):
                continue
            for ch in req:
                {"command": cmds, "enum": enums, "type": types}[ch.tag].append(ch.get("name"))
        return cmds, enums, types

    def feature(self, name):
        for f in self.features:
            if f.get("name") == name:
                return self.requires(f)
        raise KeyError(name)

    def extension(self, name):
        for x in self.extensions:
            if x.get("name") == name:
                return self.requires(x)
        raise KeyError(name)

    def extension_any(self, name):
        """(commands, enums, types) of an extension for any api (ES extensions included)."""
        for x in self.root.iter("extension"):
            if x.get("name") == name:
                cmds, enums, types = [], [], []
                for req in x.findall("require"):
                    if req.get("api") not in (None, "gles1"):
                        continue
                    for ch in req:
                        {"command": cmds, "enum": enums, "type": types}[ch.tag].append(ch.get("name"))
                return cmds, enums, types
        raise KeyError(name)

    def c_value(self, name):
        v, suffix = self.enums[name]
        return v + suffix


def uniq(seq, seen):
    """Items of seq not in seen (which is updated), order kept."""
    out = []
    for x in seq:
        if x not in seen:
            seen.add(x)
            out.append(x)
    return out


def gl1x_blocks(reg):
    """[(block name, commands, enums)] for GL 1.0 .. 1.5 and ARB_imaging, each item once.

    ARB_imaging only contributes what 1.0-1.5 do not have (glBlendColor etc. became 1.4)."""
    seen_c, seen_e, out = set(), set(), []
    for f in GL1X_FEATURES + [IMAGING]:
        c, e, _ = reg.extension(f) if f == IMAGING else reg.feature(f)
        out.append((f, uniq(c, seen_c), uniq(e, seen_e)))
    return out


def fmt_define(name, value):
    return "#define %-40s %s" % (name, value) if len(name) < 40 else "#define %s %s" % (name, value)


def write(path, text):
    os.makedirs(os.path.dirname(path), exist_ok=True)
    with open(path, "w", newline="\n") as fh:
        fh.write(text)
    print("wrote %s (%d lines)" % (os.path.relpath(path, REPO), text.count("\n")))


# ------------------------------------------------------------------------------ gl.h

def gen_gl_h(reg):
    L = []
    L.append("""/*
 * GL/gl.h for softgl: OpenGL 1.0 - 1.5 (compatibility profile) and GL_ARB_imaging.
 * Generated by tools/gen_gl.py from the Khronos registry (gl.xml); do not edit.
 * Drop-in replacement for Mesa's gl.h: same include guards, same GLAPI/GLAPIENTRY/APIENTRY
 * macros, and it includes <GL/glext.h> at the end unless GL_GLEXT_LEGACY is defined.
 */

#ifndef __gl_h_
#ifndef __GL_H__
#define __gl_h_
#define __GL_H__

/* System-specific linkage/calling-convention macros, as Mesa's gl.h defines them. */
#if defined(_WIN32) && !defined(__WIN32__) && !defined(__CYGWIN__)
#define __WIN32__
#endif

#if defined(__WIN32__) && !defined(__CYGWIN__)
#  if (defined(_MSC_VER) || defined(__MINGW32__)) && defined(BUILD_GL32)
#    define GLAPI __declspec(dllexport)
#  elif (defined(_MSC_VER) || defined(__MINGW32__)) && defined(_DLL)
#    define GLAPI __declspec(dllimport)
#  else
#    define GLAPI extern
#  endif
#  if defined(__MINGW32__) && defined(GL_NO_STDCALL) || defined(UNDER_CE)
#    define GLAPIENTRY
#  else
#    define GLAPIENTRY __stdcall
#  endif
#elif defined(__CYGWIN__) && defined(USE_OPENGL32)
#  define GLAPI extern
#  define GLAPIENTRY __stdcall
#elif (defined(__GNUC__) && __GNUC__ >= 4) || (defined(__SUNPRO_C) && (__SUNPRO_C >= 0x590))
#  define GLAPI __attribute__((visibility("default")))
#  define GLAPIENTRY
#endif

#if defined(_WIN32) && !defined(APIENTRY) && !defined(__CYGWIN__)
#ifndef WIN32_LEAN_AND_MEAN
#define WIN32_LEAN_AND_MEAN 1
#endif
#include <windows.h>
#endif

#ifndef GLAPI
#define GLAPI extern
#endif

#ifndef GLAPIENTRY
#define GLAPIENTRY
#endif

#ifndef APIENTRY
#define APIENTRY GLAPIENTRY
#endif

/* "P" suffix to be used for a pointer to a function */
#ifndef APIENTRYP
#define APIENTRYP APIENTRY *
#endif

#ifndef GLAPIENTRYP
#define GLAPIENTRYP GLAPIENTRY *
#endif

#include <stddef.h> /* ptrdiff_t for GLintptr, GLsizeiptr */

#ifdef __cplusplus
extern "C" {
#endif
""")
    # GL_ARB_imaging's declarations are here (as in Mesa's gl.h); its macro only once the
    # extension is listed, so that a program testing the macro takes it only then.
    for f in GL1X_FEATURES:
        L.append("#define %s 1" % f)
    if IMAGING not in UNLISTED:
        L.append("#define %s 1" % IMAGING)
    L.append("")
    L.append("/* Data types */")
    for name, ctype in GL_H_TYPES:
        L.append("typedef %s %s;" % (ctype, name))
    blocks = gl1x_blocks(reg)
    for name, _, enums in blocks:
        L.append("")
        L.append("/* %s enums */" % name)
        for e in enums:
            L.append(fmt_define(e, reg.c_value(e)))
    for name, cmds, _ in blocks:
        L.append("")
        L.append("/* %s functions */" % name)
        for c in cmds:
            cmd = reg.commands[c]
            L.append("GLAPI %sGLAPIENTRY %s(%s);" % (cmd.ret_decl(), c, cmd.param_list()))
    # glext.h provides PFN typedefs for 1.2+; it skips its 1.2-1.5/ARB_imaging blocks because
    # we define those version macros, so they must come from here.
    for name, cmds, _ in blocks:
        if name in ("GL_VERSION_1_0", "GL_VERSION_1_1") or not cmds:
            continue
        L.append("")
        L.append("/* %s function pointer types */" % name)
        for c in cmds:
            L.append(pfn_typedef(reg.commands[c]))
    L.append("""
#ifdef __cplusplus
}
#endif

/* Extensions and GL 2.0+ (like Mesa's gl.h). */
#if !defined(GL_GLEXT_LEGACY)
#include <GL/glext.h>
#endif

#endif /* __GL_H__ */
#endif /* __gl_h_ */
""")
    return "\n".join(L)


def pfn_typedef(cmd):
    return "typedef %s(APIENTRYP PFN%sPROC) (%s);" % (cmd.ret_decl(), cmd.name.upper(), cmd.param_list())


# ------------------------------------------------------------------------------ glext.h

def extension_sort_key(x):
    """Khronos' glext.h order: ARB, KHR, OES extensions first, then the rest, by name."""
    name = x.get("name")
    vendor = name.split("_")[1]
    return ({"ARB": 0, "KHR": 1, "OES": 2}.get(vendor, 3), name)


def int64_preamble():
    # C89 has no 64-bit integer type: GNU compilers accept long long under __extension__
    # (no -pedantic error); C99 has <stdint.h>, and so has every C++ compiler we target (C++11
    # officially; g++ in C++98 mode too, where `long long` is a -pedantic error even with
    # __extension__).
    return """/* 64-bit integers without <KHR/khrplatform.h>. */
#if (defined(__STDC_VERSION__) && __STDC_VERSION__ >= 199901L) || defined(__cplusplus)
#include <stdint.h>
typedef int64_t softgl_int64_t;
typedef uint64_t softgl_uint64_t;
#elif defined(_MSC_VER)
typedef signed __int64 softgl_int64_t;
typedef unsigned __int64 softgl_uint64_t;
#elif defined(__GNUC__)
__extension__ typedef long long softgl_int64_t;
__extension__ typedef unsigned long long softgl_uint64_t;
#else
typedef long long softgl_int64_t;
typedef unsigned long long softgl_uint64_t;
#endif"""


def gen_glext_h(reg, glext_version):
    L = []
    L.append("""/*
 * GL/glext.h for softgl: OpenGL 2.0 - 4.6 (compatibility profile) and every extension the
 * Khronos registry lists as supported for api "gl".
 * Generated by tools/gen_gl.py from the Khronos registry (gl.xml); do not edit.
 * Include <GL/gl.h> (which includes this file) rather than this file alone.
 * Prototypes are declared only with GL_GLEXT_PROTOTYPES; PFN...PROC types always.
 */
#ifndef __gl_glext_h_
#define __gl_glext_h_ 1

#include <stddef.h>
""")
    L.append(int64_preamble())
    L.append("""
#ifdef __cplusplus
extern "C" {
#endif

#if defined(_WIN32) && !defined(APIENTRY) && !defined(__CYGWIN__) && !defined(__SCITECH_SNAP__)
#ifndef WIN32_LEAN_AND_MEAN
#define WIN32_LEAN_AND_MEAN 1
#endif
#include <windows.h>
#endif

#ifndef APIENTRY
#define APIENTRY
#endif
#ifndef APIENTRYP
#define APIENTRYP APIENTRY *
#endif
#ifndef GLAPI
#define GLAPI extern
#endif
""")
    L.append("#define GL_GLEXT_VERSION %s" % glext_version)
    L.append("")
    # Types beyond gl.h's, all up front and unconditional (registry order keeps dependencies
    # such as GLvdpauSurfaceNV -> GLintptr satisfied), so a predefined GL_VERSION_x_y or
    # extension macro can never hide a type a later block needs.
    L.append("/* Registry types not defined by gl.h */")
    have = {n for n, _ in GL_H_TYPES}
    for name, text in reg.types:
        if name in have:
            continue
        have.add(name)
        for k, v in KHRONOS_TYPES.items():
            text = re.sub(r"\b%s\b" % k, v, text)
        L.append(text)
    # Everything gl.h already declares counts as emitted: Khronos' glext.h likewise declares
    # each enum/command once, in the first block that requires it.
    seen_c, seen_e = set(), set()
    for _, c, e in gl1x_blocks(reg):
        seen_c.update(c)
        seen_e.update(e)
    blocks = []
    for f in reg.features:
        m = re.match(r"GL_VERSION_(\d)_(\d)$", f.get("name"))
        if m and (int(m.group(1)), int(m.group(2))) >= (2, 0):
            blocks.append(f)
    blocks += sorted(reg.extensions, key=extension_sort_key)
    for b in blocks:
        name = b.get("name")
        cmds, enums, _ = Registry.requires(b)
        cmds, enums = uniq(cmds, seen_c), uniq(enums, seen_e)
        L.append("")
        L.append("#ifndef %s" % name)
        L.append("#define %s 1" % name)
        for e in enums:
            L.append(fmt_define(e, reg.c_value(e)))
        for c in cmds:
            L.append(pfn_typedef(reg.commands[c]))
        if cmds:
            L.append("#ifdef GL_GLEXT_PROTOTYPES")
            for c in cmds:
                cmd = reg.commands[c]
                L.append("GLAPI %sAPIENTRY %s (%s);" % (cmd.ret_decl(), c, cmd.param_list()))
            L.append("#endif")
        L.append("#endif /* %s */" % name)
    L.append("""
#ifdef __cplusplus
}
#endif

#endif /* __gl_glext_h_ */
""")
    return "\n".join(L)


# ------------------------------------------------------------------------------ osmesa.h

# The OSMesa entry points softgl implements (OSMesaPostprocess is left out on purpose).
OSMESA_FUNCS = [
    "OSMesaCreateContext", "OSMesaCreateContextExt", "OSMesaCreateContextAttribs",
    "OSMesaDestroyContext", "OSMesaMakeCurrent", "OSMesaGetCurrentContext", "OSMesaPixelStore",
    "OSMesaGetIntegerv", "OSMesaGetDepthBuffer", "OSMesaGetColorBuffer", "OSMesaGetProcAddress",
    "OSMesaColorClamp",
]


def gen_osmesa_h(list_path):
    protos, defines = {}, []
    with open(list_path) as fh:
        for line in fh:
            line = line.rstrip("\n")
            if not line or line.startswith("#"):
                continue
            cols = line.split("\t")
            if cols[0] == "@define":
                # "0x1908  (= GL_RGBA)": Mesa's header spells these with the GL name
                m = re.match(r"(\S+)(?:\s+\(= (GL_\w+)\))?", cols[2])
                defines.append((cols[1], m.group(2) or m.group(1)))
            else:
                protos[cols[0]] = cols[2]
    missing = [f for f in OSMESA_FUNCS if f not in protos]
    if missing:
        sys.exit("error: %s lacks %s" % (list_path, " ".join(missing)))
    L = ["""/*
 * GL/osmesa.h for softgl: Mesa's off-screen rendering API (the subset softgl implements).
 * Generated by tools/gen_gl.py from shared/osmesa-functions.txt; do not edit.
 */
#ifndef OSMESA_H
#define OSMESA_H

#include <GL/gl.h>

#ifdef __cplusplus
extern "C" {
#endif
"""]
    for n, v in defines:
        L.append(fmt_define(n, v))
    L.append("")
    L.append("typedef struct osmesa_context *OSMesaContext;")
    L.append("")
    L.append("typedef void (*OSMESAproc)(void);")
    L.append("")
    for f in OSMESA_FUNCS:
        m = re.match(r"(.*?)\b(%s)\((.*)\);$" % f, protos[f])
        ret = m.group(1).strip()
        sep = "" if ret.endswith("*") else " "
        L.append("GLAPI %s%sGLAPIENTRY %s(%s);" % (ret, sep, f, m.group(3)))
        L.append("")
    L.append("""#ifdef __cplusplus
}
#endif

#endif /* OSMESA_H */
""")
    return "\n".join(L)


# ------------------------------------------------------------------------------ enums.rs

def gen_enums_rs(reg):
    L = ["//! Generated by tools/gen_gl.py from the Khronos registry; do not edit.",
         "//!",
         "//! GL 1.0 - 1.5 (compatibility profile) and GL_ARB_imaging enum values.",
         "#![allow(missing_docs)]",
         "#![allow(clippy::unreadable_literal)]",
         "",
         "use super::types::GLenum;"]
    for name, _, enums in gl1x_blocks(reg):
        L.append("")
        L.append("// %s" % name)
        for e in enums:
            v, _ = reg.enums[e]
            n = int(v, 0)
            if not 0 <= n <= 0xFFFFFFFF:
                continue  # e.g. 64-bit sentinels: not a GLenum
            # lowercase hex, registry's digit count kept (clippy: no mixed-case literals)
            lit = v.lower() if v.lower().startswith("0x") else str(n)
            L.append("pub const %s: GLenum = %s;" % (e, lit))
    # The listed extensions' enums with values of their own (the rest are 1.x values under
    # other names, which the code spells the core way).
    # An extension enum is an alias only when a core enum has its value and its name without
    # the suffix: GL_MAP_READ_BIT (1, as GL_LINES) and GL_ABGR_EXT (0x8000, as GL_HINT_BIT)
    # are not.
    core_values = {int(reg.enums[e][0], 0) for _, _, es in gl1x_blocks(reg) for e in es}
    core_names = {e for _, _, es in gl1x_blocks(reg) for e in es}
    suffixed = re.compile(r"_(ARB|EXT|NV|SGIS|IBM|APPLE|INGR|ATI|S3|SGI|SGIX|MESA|WIN)$")
    seen = set()
    for name, _, _ in listed_extensions(reg):
        _, enums, _ = reg.extension(UNREGISTERED.get(name, name))
        enums = list(enums) + EXTRA_ENUMS.get(name, [])
        own = [e for e in uniq(enums, seen) if e not in core_names
               and (int(reg.enums[e][0], 0) not in core_values or not suffixed.search(e)
                    or suffixed.sub("", e) not in core_names)]
        if own:
            L.append("")
            L.append("// %s" % name)
            for e in own:
                L.append("pub const %s: GLenum = %s;" % (e, reg.enums[e][0].lower()))
    # OpenGL ES 1.1's own enums (GL_FIXED) and those of the ES extensions an ES context lists.
    es = list(GLES1_ENUMS)
    for name, _ in sorted(GLES1_EXTENSIONS):
        es += reg.extension_any(name)[1]
    es = [e for e in uniq(es, seen) if e not in core_names]
    if es:
        L.append("")
        L.append("// OpenGL ES 1.1 and its extensions")
        for e in es:
            L.append("pub const %s: GLenum = %s;" % (e, reg.enums[e][0].lower()))
    return "\n".join(L) + "\n"


# ------------------------------------------------------------------------------ attrib_gen.rs

ATTRIB_RE = re.compile(
    r"^gl(Vertex|Color|Normal|TexCoord|MultiTexCoord|SecondaryColor|RasterPos|WindowPos)([1-4])"
    r"(b|s|i|f|d|ub|us|ui)(v?)$")
# which component counts / types the immediate-mode attribute commands come in
ATTRIB_FORMS = {
    "Vertex": ({2, 3, 4}, {"s", "i", "f", "d"}),
    "Color": ({3, 4}, {"b", "s", "i", "f", "d", "ub", "us", "ui"}),
    "Normal": ({3}, {"b", "s", "i", "f", "d"}),
    "TexCoord": ({1, 2, 3, 4}, {"s", "i", "f", "d"}),
    "MultiTexCoord": ({1, 2, 3, 4}, {"s", "i", "f", "d"}),  # GL 1.3; first parameter: target
    "SecondaryColor": ({3}, {"b", "s", "i", "f", "d", "ub", "us", "ui"}),  # GL 1.4
    "RasterPos": ({2, 3, 4}, {"s", "i", "f", "d"}),
    "WindowPos": ({2, 3}, {"s", "i", "f", "d"}),  # GL 1.4
}
# attribute kinds whose commands take the texture unit (GLenum target) first
TARGETED = {"MultiTexCoord"}
RUST_TYPE = {"GLbyte": "GLbyte", "GLshort": "GLshort", "GLint": "GLint", "GLfloat": "GLfloat",
             "GLdouble": "GLdouble", "GLubyte": "GLubyte", "GLushort": "GLushort", "GLuint": "GLuint"}
RUST_KEYWORDS = {"type", "ref", "in", "fn", "mod", "impl", "use", "self", "box", "match", "loop"}


def to_f32(kind, suffix, x):
    """Rust expression converting component x to f32 (GL 1.5 spec table 2.9 for colors and
    normals; vertex and texture coordinates convert integers by value)."""
    if suffix == "f":
        return x
    if suffix == "d" or kind in ("Vertex", "TexCoord", "MultiTexCoord", "RasterPos", "WindowPos"):
        return "%s as f32" % x
    # normalised: unsigned c/(2^n-1), signed (2c+1)/(2^n-1); 32-bit ones in f64 (exact)
    return {
        "ub": "f32::from(%s) / 255.0" % x,
        "b": "(2.0 * f32::from(%s) + 1.0) / 255.0" % x,
        "us": "f32::from(%s) / 65_535.0" % x,
        "s": "(2.0 * f32::from(%s) + 1.0) / 65_535.0" % x,
        "ui": "(f64::from(%s) / 4_294_967_295.0) as f32" % x,
        "i": "((2.0 * f64::from(%s) + 1.0) / 4_294_967_295.0) as f32" % x,
    }[suffix]


def core_call(kind, args):
    """Call of the immediate-mode core function, filling the spec's defaults."""
    if kind == "Vertex":
        full = args + ["0.0", "1.0"][len(args) - 2:] if len(args) < 4 else args
        return "super::immediate::vertex(%s)" % ", ".join(full)
    if kind == "RasterPos":
        full = args + ["0.0", "1.0"][len(args) - 2:] if len(args) < 4 else args
        return "super::pixels::raster_pos(%s)" % ", ".join(full)
    if kind == "WindowPos":
        return "super::pixels::window_pos(%s)" % ", ".join(args + (["0.0"] if len(args) == 2 else []))
    if kind == "Color":
        return "super::immediate::color(%s)" % ", ".join(args + (["1.0"] if len(args) == 3 else []))
    if kind == "Normal":
        return "super::immediate::normal(%s)" % ", ".join(args)
    if kind == "SecondaryColor":
        return "super::immediate::secondary_color(%s)" % ", ".join(args)
    if kind == "MultiTexCoord":
        return "super::immediate::multi_tex_coord(target, %s)" % ", ".join(
            args + ["0.0", "0.0", "1.0"][len(args) - 1:])
    return "super::immediate::tex_coord(%s)" % ", ".join(args + ["0.0", "0.0", "1.0"][len(args) - 1:])


def rust_call_stmt(call):
    """'    f(a, b);' as rustfmt lays it out: one argument per line when over 100 columns."""
    line = "    %s;" % call
    if len(line) <= 100:
        return line
    func, args = call.split("(", 1)
    parts = [a.strip() for a in split_args(args[:-1])]
    return "\n".join(["    %s(" % func] + ["        %s," % a for a in parts] + ["    );"])


def split_args(s):
    """Split a Rust argument list at top-level commas."""
    out, depth, cur = [], 0, ""
    for ch in s:
        if ch == "," and depth == 0:
            out.append(cur)
            cur = ""
            continue
        depth += {"(": 1, ")": -1}.get(ch, 0)
        cur += ch
    return out + [cur]


def rust_ident(name):
    return name + "_" if name in RUST_KEYWORDS else name


def gen_attrib_rs(reg):
    gl10 = []
    for f in ("GL_VERSION_1_0", "GL_VERSION_1_3", "GL_VERSION_1_4"):
        gl10 += reg.feature(f)[0]
    by_value = {}
    ptr_forms = []
    for c in gl10:
        m = ATTRIB_RE.match(c)
        if not m:
            continue
        kind, n, suffix, vec = m.group(1), int(m.group(2)), m.group(3), m.group(4)
        counts, suffixes = ATTRIB_FORMS[kind]
        if n not in counts or suffix not in suffixes:
            continue
        if vec:
            ptr_forms.append((c, kind, n, suffix))
        else:
            by_value[(kind, n, suffix)] = c
    # the by-value variant supplies the component names for the pointer variant
    L = ["//! Generated by tools/gen_gl.py from the Khronos registry; do not edit.",
         "//!",
         "//! C entry points of the immediate-mode attribute variants (glVertex*, glColor*,",
         "//! glNormal*, glTexCoord*, glMultiTexCoord*, glSecondaryColor*, glRasterPos*,",
         "//! glWindowPos*): each converts its",
         "//! components to f32 (GL 1.5 spec",
         "//! table 2.9), fills in missing components with the spec's defaults and calls the",
         "//! core function in `super::immediate`.",
         "#![allow(missing_docs, non_snake_case)]",
         "#![allow(clippy::missing_safety_doc)]",
         "#![allow(clippy::cast_lossless, clippy::cast_precision_loss)]",
         "#![allow(clippy::unreadable_literal)]",
         "",
         "use crate::gl::types::*;"]
    count = 0
    for c in gl10:
        m = ATTRIB_RE.match(c)
        if not m or (m.group(1), int(m.group(2)), m.group(3)) not in by_value:
            continue
        kind, n, suffix, vec = m.group(1), int(m.group(2)), m.group(3), m.group(4)
        base = reg.commands[by_value[(kind, n, suffix)]]
        targeted = kind in TARGETED
        params = base.params[1:] if targeted else base.params
        names = [rust_ident(p[1]) for p in params]
        ctype = params[0][2]
        assert len(names) == n and all(p[2] == ctype for p in params), c
        conv = [to_f32(kind, suffix, x) for x in names]
        L.append("")
        L.append("#[no_mangle]")
        tparam = "target: GLenum, " if targeted else ""
        if not vec:
            sig = ", ".join("%s: %s" % (x, RUST_TYPE[ctype]) for x in names)
            L.append("pub extern \"C\" fn %s(%s%s) {" % (c, tparam, sig))
        else:
            cmd = reg.commands[c]
            vparams = cmd.params[1:] if targeted else cmd.params
            assert len(vparams) == 1 and vparams[0][2] == ctype, c
            assert vparams[0][3] in (None, str(n)), c
            p = rust_ident(vparams[0][1])
            L.append("pub unsafe extern \"C\" fn %s(%s%s: *const %s) {" % (c, tparam, p, RUST_TYPE[ctype]))
            L.append("    if %s.is_null() {" % p)
            L.append("        return;")
            L.append("    }")
            L.append("    // SAFETY: the GL spec requires `%s` to point to at least %d %s values;"
                     % (p, n, ctype))
            L.append("    // NULL was rejected above, and unaligned pointers are tolerated.")
            reads = ["core::ptr::read_unaligned(%s)" % (p if i == 0 else "%s.add(%d)" % (p, i))
                     for i in range(n)]
            if n == 1:
                L.append("    let %s = unsafe { %s };" % (names[0], reads[0]))
            else:
                L.append("    let (%s) = unsafe {" % ", ".join(names))
                L.append("        (")
                for r in reads:
                    L.append("            %s," % r)
                L.append("        )")
                L.append("    };")
        L.append(rust_call_stmt(core_call(kind, conv)))
        L.append("}")
        count += 1
    expected = sum(len(cn) * len(sf) * 2 for cn, sf in ATTRIB_FORMS.values())
    if count != expected:
        sys.exit("error: found %d attribute commands in the registry, expected %d" % (count, expected))
    return "\n".join(L) + "\n"


# ------------------------------------------------------------------------------ extensions

# GL_EXTENSIONS: every extension whose functionality softgl implements completely, with the
# extension's own enums and entry points.  Most are GL 1.x core features under their older
# names; the note says where the rest of the extension lives when it is not a pure alias.
# (name, year, note): the string lists them by year, then name, as Mesa orders its list (the
# years are those of Mesa's extension table), so programs that print or parse it see the
# same order.
GL_EXTENSIONS = [
    ("GL_APPLE_packed_pixels", 2002, "core 1.2 (not in gl.xml; EXT_packed_pixels' enums)"),
    ("GL_ARB_depth_texture", 2001, "core 1.4"),
    ("GL_ARB_copy_buffer", 2008, "glCopyBufferSubData and the copy bindings: capi/buffer.rs"),
    ("GL_ARB_map_buffer_range", 2008, "glMapBufferRange on the store itself: capi/buffer.rs"),
    ("GL_ARB_multisample", 1994, "core 1.3; no visual has sample buffers (SAMPLE_BUFFERS 0 is allowed)"),
    ("GL_ARB_multitexture", 1998, "core 1.3"),
    ("GL_ARB_occlusion_query", 2001, "core 1.5"),
    ("GL_ARB_point_parameters", 1997, "core 1.4"),
    ("GL_ARB_point_sprite", 2003, "square sprites, COORD_REPLACE per unit: raster/setup.rs sprite_point"),
    ("GL_ARB_shadow", 2001, "core 1.4"),
    ("GL_ARB_texture_border_clamp", 2000, "core 1.3"),
    ("GL_ARB_texture_compression", 2000, "core 1.3; generic RGB/RGBA formats stored as S3TC in 2D/3D, as Mesa"),
    ("GL_ARB_texture_cube_map", 1999, "core 1.3"),
    ("GL_ARB_texture_env_add", 1999, "core 1.3"),
    ("GL_ARB_texture_env_combine", 2001, "core 1.3"),
    ("GL_ARB_texture_env_crossbar", 2001, "core 1.4"),
    ("GL_ARB_texture_env_dot3", 2001, "core 1.3"),
    ("GL_ARB_texture_mirrored_repeat", 2001, "core 1.4"),
    ("GL_ARB_transpose_matrix", 1999, "core 1.3"),
    ("GL_ARB_vertex_buffer_object", 2003, "core 1.5"),
    ("GL_ARB_window_pos", 2001, "core 1.4"),
    ("GL_EXT_abgr", 1995, "GL_ABGR_EXT pixel groups in every pixel command: texture/upload.rs, framebuffer/read_pixels.rs"),
    ("GL_EXT_bgra", 1995, "core 1.2"),
    ("GL_EXT_blend_color", 1995, "core 1.4"),
    ("GL_EXT_blend_equation_separate", 2003, "glBlendEquationSeparateEXT: capi/fragment.rs"),
    ("GL_ATI_blend_equation_separate", 2003, "EXT_blend_equation_separate, named glBlendEquationSeparateATI (not in gl.xml)"),
    ("GL_EXT_blend_func_separate", 1999, "core 1.4"),
    ("GL_EXT_blend_logic_op", 1995, "glBlendEquation(GL_LOGIC_OP): fragment/mod.rs"),
    ("GL_EXT_blend_minmax", 1995, "core 1.4"),
    ("GL_EXT_blend_subtract", 1995, "core 1.4"),
    ("GL_EXT_compiled_vertex_array", 1996, "glLockArraysEXT as client state, no caching: context/arrays.rs"),
    ("GL_EXT_copy_texture", 1995, "core 1.1/1.2"),
    ("GL_EXT_draw_range_elements", 1997, "core 1.2"),
    ("GL_EXT_fog_coord", 1999, "core 1.4"),
    ("GL_EXT_multi_draw_arrays", 1999, "core 1.4"),
    ("GL_EXT_packed_pixels", 1997, "core 1.2"),
    ("GL_EXT_point_parameters", 1997, "core 1.4"),
    ("GL_EXT_polygon_offset", 1995, "glPolygonOffsetEXT's bias in depth-range units: capi/ext.rs"),
    ("GL_EXT_rescale_normal", 1997, "core 1.2"),
    ("GL_EXT_secondary_color", 1999, "core 1.4"),
    ("GL_EXT_separate_specular_color", 1997, "core 1.2"),
    ("GL_EXT_shadow_funcs", 2002, "core 1.5"),
    ("GL_EXT_stencil_two_side", 2001, "back-face stencil state by glActiveStencilFaceEXT: fragment/stencil.rs"),
    ("GL_ATI_separate_stencil", 2006, "glStencilFuncSeparateATI/glStencilOpSeparateATI: capi/fragment.rs"),
    ("GL_EXT_stencil_wrap", 2002, "core 1.4"),
    ("GL_EXT_subtexture", 1995, "core 1.1/1.2"),
    ("GL_EXT_texture3D", 1996, "core 1.2"),
    ("GL_EXT_texture_cube_map", 2001, "core 1.3 (same enum values as ARB_texture_cube_map)"),
    ("GL_EXT_texture_edge_clamp", 1997, "core 1.2 (not in gl.xml; SGIS_texture_edge_clamp's enum)"),
    ("GL_EXT_texture_env_add", 1999, "core 1.3"),
    ("GL_EXT_texture_env_combine", 2000, "core 1.3"),
    ("GL_EXT_texture_env_dot3", 2000, "its own enum values, result not scaled: texture/env.rs"),
    ("GL_EXT_texture_filter_anisotropic", 1999, "footprint probes along the major axis (max 16): texture/sample.rs aniso"),
    ("GL_EXT_texture_lod_bias", 1999, "core 1.4"),
    ("GL_EXT_texture_object", 1995, "core 1.1; the unaliased EXT entry points: capi/ext.rs"),
    ("GL_EXT_vertex_array", 1995, "core 1.1; the *PointerEXT entry points with count: capi/ext.rs"),
    ("GL_IBM_texture_mirrored_repeat", 1998, "core 1.4 (same enum value)"),
    ("GL_INGR_blend_func_separate", 1999, "core 1.4"),
    ("GL_NV_blend_square", 1999, "core 1.4"),
    ("GL_NV_point_sprite", 2001, "ARB_point_sprite plus POINT_SPRITE_R_MODE_NV (r = 0, s or r)"),
    ("GL_NV_light_max_exponent", 1999, "GL_MAX_SHININESS_NV / GL_MAX_SPOT_EXPONENT_NV are 128"),
    ("GL_NV_texgen_reflection", 1999, "core 1.3 (same enum values)"),
    ("GL_SGIS_generate_mipmap", 1997, "core 1.4"),
    ("GL_SGIS_texture_border_clamp", 1997, "core 1.3 (same enum value)"),
    ("GL_SGIS_texture_edge_clamp", 1997, "core 1.2"),
    ("GL_SGIS_texture_lod", 1997, "core 1.2"),
    ("GL_EXT_framebuffer_object", 2000, "framebuffer and renderbuffer objects: capi/fbo.rs, context/fbo.rs"),
    ("GL_EXT_framebuffer_blit", 2005, "glBlitFramebuffer: framebuffer/blit.rs"),
    ("GL_EXT_packed_depth_stencil", 2005, "DEPTH_STENCIL renderbuffers, textures and pixel paths"),
    ("GL_ARB_framebuffer_object", 2005, "the core-named FBO commands, MAX_SAMPLES 4: capi/fbo.rs"),
    ("GL_EXT_framebuffer_multisample", 2005, "4-sample renderbuffers, resolve by glBlitFramebuffer: raster/multisample.rs"),
    ("GL_ARB_pixel_buffer_object", 2004, "pixel pack/unpack buffers: capi/pbo.rs"),
    ("GL_ARB_texture_non_power_of_two", 2003, "any texture size, mipmap chains by floor(size / 2): texture/object.rs"),
    ("GL_ARB_texture_rectangle", 2004, "unnormalized coordinates, level 0 only, clamping wraps: texture/sample.rs"),
    ("GL_EXT_texture_swizzle", 2008, "GL_TEXTURE_SWIZZLE_R/G/B/A/RGBA after base-format expansion: texture/sample.rs"),
    ("GL_ARB_texture_filter_anisotropic", 2017, "EXT_texture_filter_anisotropic's functionality and enum values"),
    ("GL_ARB_texture_swizzle", 2008, "EXT_texture_swizzle's functionality and enum values"),
    ("GL_EXT_texture_rectangle", 2004, "ARB_texture_rectangle's enum values (not in gl.xml)"),
    ("GL_EXT_texture_sRGB", 2004, "sRGB formats decoded per texel before filtering: texture/format.rs, sample.rs"),
    ("GL_NV_texture_rectangle", 2000, "ARB_texture_rectangle's enum values"),
    ("GL_EXT_pixel_buffer_object", 2004, "ARB_pixel_buffer_object's functionality and enum values"),
    ("GL_EXT_texture_compression_s3tc", 2000, "DXT1/3/5 blocks, decoded once per upload: texture/s3tc.rs"),
    ("GL_EXT_texture_compression_dxt1", 2004, "EXT_texture_compression_s3tc's DXT1 formats"),
    ("GL_S3_s3tc", 1999, "RGB_S3TC/RGB4_S3TC as DXT1, RGBA_S3TC/RGBA4_S3TC as DXT3, as Mesa"),
    ("GL_ANGLE_texture_compression_dxt3", 2011, "EXT_texture_compression_s3tc's DXT3 format"),
    ("GL_ANGLE_texture_compression_dxt5", 2011, "EXT_texture_compression_s3tc's DXT5 format"),
    ("GL_ARB_framebuffer_sRGB", 1998, "EXT_framebuffer_sRGB's functionality under GL_FRAMEBUFFER_SRGB"),
    ("GL_EXT_framebuffer_sRGB", 1998, "encoded writes, linear blending into sRGB FBO images: fragment/srgb.rs"),
    ("GL_ARB_imaging", 1998, "color tables, convolution, color matrix, histogram, minmax: pixel/imaging.rs"),
    ("GL_WIN_phong_shading", 1997, "glShadeModel(GL_PHONG_WIN): per-fragment lighting, fragment/phong.rs (not in Mesa)"),
    ("GL_KHR_context_flush_control", 2014, "GL_CONTEXT_RELEASE_BEHAVIOR of GLX_ARB_context_flush_control: glx/mod.rs"),
]

# Extensions of GL_EXTENSIONS being implemented: their enums and entry points are generated,
# but the string does not list them until they are complete.
UNLISTED = set()

# Queries that gl.xml puts in a later core version but that Mesa answers once the extension
# is present (and programs written against the extension ask): the extension's entry lists
# them.
EXTRA_ENUMS = {
    "GL_ARB_copy_buffer": ["GL_COPY_READ_BUFFER_BINDING", "GL_COPY_WRITE_BUFFER_BINDING"],
    "GL_ARB_map_buffer_range": ["GL_BUFFER_ACCESS_FLAGS", "GL_BUFFER_MAP_LENGTH", "GL_BUFFER_MAP_OFFSET"],
}

# Names Mesa lists that gl.xml does not have, and the registry extension with their content.
UNREGISTERED = {"GL_EXT_texture_edge_clamp": "GL_SGIS_texture_edge_clamp",
                "GL_EXT_texture_rectangle": "GL_ARB_texture_rectangle",
                "GL_APPLE_packed_pixels": "GL_EXT_packed_pixels",
                # Mesa's name for EXT_blend_equation_separate (its entry point below).
                "GL_ATI_blend_equation_separate": "GL_EXT_blend_equation_separate",
                # OpenGL ES names in gl.xml; Mesa lists them in desktop GL too.
                "GL_EXT_texture_compression_dxt1": "GL_EXT_texture_compression_s3tc",
                "GL_ANGLE_texture_compression_dxt3": "GL_EXT_texture_compression_s3tc",
                "GL_ANGLE_texture_compression_dxt5": "GL_EXT_texture_compression_s3tc"}

# Entry points of listed extensions that gl.xml does not have (Mesa resolves them by name):
# hand-written in crate::capi, in the GetProcAddress table.
EXTRA_COMMANDS = {"GL_ATI_blend_equation_separate": ["glBlendEquationSeparateATI"]}

# C parameter/return types of gl.xml -> Rust (crate::gl::types and core::ffi).
C_TO_RUST = {"void": "c_void", "GLsizeiptrARB": "GLsizeiptr", "GLintptrARB": "GLintptr",
             "GLcharARB": "GLchar"}


def rust_type(ctext):
    """Rust type of a C declaration without its name ('const GLfloat *', 'void **')."""
    t = norm_ws(ctext.replace("*", " * "))
    stars = t.split("*")
    base = stars[0].split()
    const = "const" in base
    base = [b for b in base if b != "const"]
    assert len(base) == 1, ctext
    out = C_TO_RUST.get(base[0], base[0])
    levels = stars[1:]
    for i, after in enumerate(levels):
        # the first '*' is qualified by the base's const; each later one by a const after
        # the previous '*'
        c = const if i == 0 else "const" in levels[i - 1].split()
        out = ("*const " if c else "*mut ") + out
    return out


def rust_params(cmd):
    out = []
    for ctext, name, _, _ in cmd.params:
        decl = ctext[: len(ctext) - len(name)] if ctext.endswith(name) else ctext
        out.append((rust_ident(name), rust_type(decl)))
    return out


def listed_extensions(reg):
    """[(name, note, commands)] of GL_EXTENSIONS, checked against the registry."""
    out = []
    for name, year, note in sorted(GL_EXTENSIONS, key=lambda x: (x[1], x[0])):
        src = UNREGISTERED.get(name, name)
        cmds, _, _ = reg.extension(src)
        out.append((name, note, cmds))
    return out


# GLX_EXTENSIONS (glXQueryExtensionsString, glXGetClientString(GLX_EXTENSIONS)).
GLX_EXTENSIONS = ["GLX_ARB_context_flush_control", "GLX_ARB_create_context", "GLX_ARB_create_context_profile",
                  "GLX_ARB_get_proc_address", "GLX_ARB_multisample", "GLX_EXT_visual_info",
                  "GLX_MESA_query_renderer"]
GLX_FEATURES = ["GLX_VERSION_1_0", "GLX_VERSION_1_1", "GLX_VERSION_1_2", "GLX_VERSION_1_3",
                "GLX_VERSION_1_4"]
DEFAULT_GLX_REGISTRY = os.path.join(REPO, "..", "shared", "khronos", "glx.xml")


def glx_commands(glx_path):
    """GLX 1.0-1.4 and the GLX_EXTENSIONS' commands, from glx.xml."""
    root = ET.parse(glx_path).getroot()
    out = []
    blocks = [f for f in root.findall("feature") if f.get("name") in GLX_FEATURES]
    blocks += [x for x in root.iter("extension") if x.get("name") in GLX_EXTENSIONS]
    found = {x.get("name") for x in blocks}
    missing = sorted(set(GLX_FEATURES + GLX_EXTENSIONS) - found)
    if missing:
        sys.exit("error: not in glx.xml: %s" % ", ".join(missing))
    for b in blocks:
        for req in b.findall("require"):
            out += [c.get("name") for c in req.findall("command")]
    return out


def gen_ext_rs(reg, glx_path):
    """src/capi/ext_gen.rs.  Every name in PROCS must be a function of crate::capi, so the
    compiler checks that each listed extension's unaliased entry points are written."""
    core = set()
    for f in GL1X_FEATURES:
        core.update(reg.feature(f)[0])
    hand = core | set(OSMESA_FUNCS) | set(glx_commands(glx_path))
    exts = listed_extensions(reg)
    names = [n for n, _, _ in exts if n not in UNLISTED]
    L = ["//! Generated by tools/gen_gl.py from the Khronos registry; do not edit.",
         "//!",
         "//! The extension surface: `GL_EXTENSIONS`, the extension entry points that gl.xml",
         "//! marks as aliases of GL 1.0-1.5 commands or of the hand-written commands of the",
         "//! listed extensions (each calls its target: the same command under another name),",
         "//! and the name -> address table that OSMesaGetProcAddress and glXGetProcAddress search.",
         "#![allow(missing_docs, non_snake_case, unused_unsafe)]",
         "#![allow(clippy::missing_safety_doc, clippy::too_many_arguments)]",
         "",
         "use crate::gl::types::*;",
         "use core::ffi::c_void;",
         "",
         "/// GL_EXTENSIONS as Mesa formats it: each name followed by one space.",
         "pub const EXTENSIONS: &[u8] = b\"%s\\0\";" % "".join(n + " " for n in names),
         "",
         "/// GLX_EXTENSIONS: the names separated by spaces, as Mesa's GLX.",
         "pub const GLX_EXTENSIONS: &[u8] = b\"%s\\0\";" % " ".join(sorted(GLX_EXTENSIONS))]
    # An extension command is hand-written (in crate::capi) unless gl.xml marks it an alias
    # of a GL 1.0-1.5 command or of another listed extension's hand-written command (e.g.
    # glGenFramebuffersEXT of ARB_framebuffer_object's glGenFramebuffers), which the
    # generated function calls.
    ext_cmds = {c for _, _, cmds in exts for c in cmds if c not in core and c not in hand}
    unaliased = {c for c in ext_cmds if reg.commands[c].alias not in core | ext_cmds}
    aliases = []
    for c in sorted(ext_cmds - unaliased):
        target = reg.commands[c].alias
        while target not in core and target not in unaliased:
            target = reg.commands[target].alias
        aliases.append((c, target))
    hand |= unaliased
    hand |= {c for n, _, _ in exts for c in EXTRA_COMMANDS.get(n, [])}
    seen = set()
    for c, target in sorted(set(aliases)):
        if c in seen:
            continue
        seen.add(c)
        cmd = reg.commands[target]
        params = rust_params(cmd)
        ptr = any("*" in t for _, t in params)
        sig = ", ".join("%s: %s" % p for p in params)
        ret = rust_type(cmd.ret) if cmd.ret != "void" else None
        L.append("")
        L.append("#[no_mangle]")
        L.append("pub %sextern \"C\" fn %s(%s)%s {" % ("unsafe " if ptr else "", c, sig,
                                                      " -> %s" % ret if ret else ""))
        L.append("    // SAFETY: gl.xml declares %s an alias of %s: same arguments, same contract." % (c, target))
        L.append("    unsafe { super::%s(%s) }" % (target, ", ".join(n for n, _ in params)))
        L.append("}")
    gles_text, gles_names = gen_gles1_rs(reg, core | hand)
    procs = sorted(hand | seen | gles_names)
    gles_text += gen_es_guards(reg, [p for p in procs if not es_alias(reg, p, gles_names)], dict(aliases))
    L.append("")
    L.append("/// A function's address in [`PROCS`].")
    L.append("#[derive(Clone, Copy)]")
    L.append("pub(crate) struct Proc(pub *const ());")
    L.append("// SAFETY: the addresses of functions, never written through.")
    L.append("unsafe impl Sync for Proc {}")
    L.append("")
    L.append("/// Every exported entry point, sorted by name (binary search).")
    L.append("pub(crate) static PROCS: [(&str, Proc); %d] = [" % len(procs))
    for n in procs:
        L.append("    (\"%s\", Proc(super::%s as *const ())),"  % (n, n))
    L.append("];")
    return "\n".join(L) + "\n", gles_text


# ------------------------------------------------------------------------------ OpenGL ES 1.1

# OpenGL ES 1.1 common profile (gl.xml's gles1 feature GL_VERSION_ES_CM_1_0, which is 1.1's
# command list) and the ES extensions softgl implements completely in an ES context: the
# list of GL_EXTENSIONS an ES 1.1 context reports, in Mesa's ES1 order (by name).
GLES1_FEATURE = "GL_VERSION_ES_CM_1_0"
GLES1_EXTENSIONS = [
    ("GL_OES_compressed_paletted_texture", "the 10 PALETTE formats decoded at upload: texture/paletted.rs"),
    ("GL_OES_draw_texture", "glDrawTex*OES: a window-space rectangle through the pipeline: capi/gles.rs"),
    ("GL_OES_fixed_point", "the x commands under their OES names (aliases of ES 1.1's)"),
    ("GL_OES_matrix_get", "the FLOAT_AS_INT_BITS matrix queries: capi/gles.rs"),
    ("GL_OES_point_size_array", "glPointSizePointerOES; points drawn one size at a time: capi/gles.rs"),
    ("GL_OES_point_sprite", "ARB_point_sprite's enums and functionality"),
    ("GL_OES_read_format", "IMPLEMENTATION_COLOR_READ_FORMAT/TYPE: GL_RGBA, GL_UNSIGNED_BYTE"),
    ("GL_OES_single_precision", "the f commands under their OES names (aliases of ES 1.1's)"),
]
# ES 1.1 commands whose scalar GLfixed parameters are all real values (each converted with
# f = x / 65536): generated as calls of their float counterpart.  The other x commands take
# an enum or a vector in a GLfixed, or return values; they are written in capi/gles.rs.
GLES1_HAND = {"glClearDepthf", "glClipPlanef", "glDepthRangef", "glFrustumf", "glGetClipPlanef",
              "glOrthof", "glClipPlanex", "glGetClipPlanex", "glFogx", "glFogxv", "glGetFixedv",
              "glGetLightxv", "glGetMaterialxv", "glGetTexEnvxv", "glGetTexParameterxv",
              "glLightModelx", "glLightModelxv", "glLightxv", "glLoadMatrixx", "glMaterialxv",
              "glMultMatrixx", "glPointParameterxv", "glTexEnvx", "glTexEnvxv", "glTexParameterx",
              "glTexParameterxv", "glPointSizePointerOES"}
# ES enums that no GL 1.x block or listed desktop extension has given crate::gl.
GLES1_ENUMS = ["GL_FIXED"]


def gles1_commands(reg):
    """ES 1.1's commands (common profile) and the ES extensions' (with OES alias targets)."""
    cmds = []
    for f in reg.root.findall("feature"):
        if f.get("name") == GLES1_FEATURE:
            for req in f.findall("require"):
                if req.get("profile") not in (None, "common"):
                    continue
                cmds += [c.get("name") for c in req.findall("command")]
    aliases = {}
    for x in reg.root.iter("extension"):
        if x.get("name") not in dict(GLES1_EXTENSIONS):
            continue
        for req in x.findall("require"):
            if req.get("api") not in (None, "gles1"):
                continue
            for c in req.findall("command"):
                n = c.get("name")
                # gl.xml marks only some OES names aliases; every one is its ES 1.1 command
                # without the suffix (OES_fixed_point, OES_single_precision).
                if n.endswith("OES") and n[:-3] in cmds:
                    aliases[n] = n[:-3]
                else:
                    cmds.append(n)
    return uniq(cmds, set()), aliases


def fixed_target(reg, name, known):
    """The float command an ES x command converts to: glTranslatex -> glTranslatef,
    glClearColorx -> glClearColor, glClearDepthx -> glClearDepthf."""
    base = name[:-1]
    for t in (base + "f", base):
        if t in known:
            return t
    raise KeyError(name)


def gen_gles1_rs(reg, core):
    """src/capi/gles1_gen.rs and the ES names for PROCS."""
    cmds, oes = gles1_commands(reg)
    known = set(core) | GLES1_HAND
    missing = [c for c in cmds if c.endswith("x") and c not in GLES1_HAND and c not in known]
    L = ["//! Generated by tools/gen_gl.py from the Khronos registry; do not edit.",
         "//!",
         "//! OpenGL ES 1.1 (common profile): the fixed-point commands whose GLfixed arguments",
         "//! are all real values, as calls of their float counterparts (GLfixed is s15.16:",
         "//! f32 = x as f32 / 65536.0, exact to 24 significant bits; an f64 parameter takes the",
         "//! exact x as f64 / 65536.0), the OES-suffixed names of OES_fixed_point and",
         "//! OES_single_precision, and the GL_EXTENSIONS string of an ES 1.1 context.",
         "#![allow(missing_docs, non_snake_case, unused_unsafe)]",
         "#![allow(clippy::missing_safety_doc, clippy::too_many_arguments)]",
         "",
         "use crate::gl::types::*;",
         "use core::ffi::c_void;",
         "",
         "/// GLfixed (s15.16) as a float, for the float command's parameter.",
         "#[inline]",
         "fn fx(x: GLfixed) -> f32 {",
         "    x as f32 / 65536.0",
         "}",
         "",
         "/// GL_EXTENSIONS of an OpenGL ES 1.1 context, each name followed by one space.",
         "pub const ES1_EXTENSIONS: &[u8] = b\"%s\\0\";" % "".join(n + " " for n, _ in sorted(GLES1_EXTENSIONS))]
    gen = []
    for c in cmds:
        if c in GLES1_HAND or c in core or not re.search(r"x$", c) or c == "glGetFixedv":
            continue
        cmd = reg.commands[c]
        t = reg.commands[fixed_target(reg, c, known)]
        params = rust_params(cmd)
        tparams = rust_params(t)
        assert len(params) == len(tparams), c
        args = []
        for (n, ty), (_, tty) in zip(params, tparams):
            if ty in ("GLfixed", "GLclampx"):
                args.append("fxd(%s)" % n if tty in ("GLdouble", "GLclampd") else "fx(%s)" % n)
            else:
                assert ty == tty, (c, ty, tty)
                args.append(n)
        sig = ", ".join("%s: %s" % p for p in params)
        L += ["", "#[no_mangle]", "pub extern \"C\" fn %s(%s) {" % (c, sig),
              "    super::%s(%s)" % (t.name, ", ".join(args)), "}"]
        gen.append(c)
    for a, t in sorted(oes.items()):
        cmd = reg.commands[t]
        params = rust_params(cmd)
        ptr = any("*" in ty for _, ty in params)
        sig = ", ".join("%s: %s" % p for p in params)
        ret = rust_type(cmd.ret) if cmd.ret != "void" else None
        L += ["", "#[no_mangle]",
              "pub %sextern \"C\" fn %s(%s)%s {" % ("unsafe " if ptr else "", a, sig, " -> %s" % ret if ret else ""),
              "    // SAFETY: %s is OES_fixed_point's / OES_single_precision's name of %s." % (a, t),
              "    unsafe { super::%s(%s) }" % (t, ", ".join(n for n, _ in params)), "}"]
    names = set(cmds) | set(oes)
    text = "\n".join(L) + "\n"
    if "fxd(" in text:
        at = text.index("/// GL_EXTENSIONS of an OpenGL ES")
        text = (text[:at] + "/// GLfixed as a double (exact).\n#[inline]\nfn fxd(x: GLfixed) -> f64 {\n"
                "    x as f64 / 65536.0\n}\n\n" + text[at:])
    return text, names


def es_alias(reg, name, es):
    """`name` is an ES 1.1 command or gl.xml's alias of one (glActiveTextureARB of
    glActiveTexture): Mesa's dispatch gives aliases one slot, which an ES context fills."""
    seen = set()
    while name and name not in seen:
        if name in es:
            return True
        seen.add(name)
        name = reg.commands[name].alias if name in reg.commands else None
    return False


def gen_es_guards(reg, desktop, aliases):
    """The desktop-only entry points as eglGetProcAddress hands them out: each sets
    GL_INVALID_OPERATION in an OpenGL ES context (Mesa's ES dispatch gives such a name a
    no-op with that error) and is the OpenGL command in an OpenGL context. A generated
    alias has its target's signature (`aliases`: name -> target)."""
    names = [n for n in desktop if n.startswith("gl") and not n.startswith("glX") and n in reg.commands]
    L = ["", "// ---- Desktop-only commands as eglGetProcAddress hands them out (see `ES_GUARDS`)."]
    for n in names:
        cmd = reg.commands[aliases.get(n, n)]
        params = rust_params(cmd)
        ptr = any("*" in t for _, t in params)
        sig = ", ".join("%s: %s" % p for p in params)
        ret = rust_type(cmd.ret) if cmd.ret != "void" else None
        L += ["", "#[allow(clippy::missing_safety_doc)]",
              "pub %sextern \"C\" fn es_guard_%s(%s)%s {" % ("unsafe " if ptr else "", n, sig, " -> %s" % ret if ret else ""),
              "    if super::es_current() {",
              "        super::es_desktop_only();",
              "        // SAFETY: an integer or pointer type, for which all-zero is 0 / NULL." if ret else "        return;",
              ]
        if ret:
            L.append("        return unsafe { core::mem::zeroed() };")
        L += ["    }",
              "    // SAFETY: the same arguments as %s, the same contract." % n,
              "    unsafe { super::%s(%s) }" % (n, ", ".join(a for a, _ in params)), "}"]
    L += ["", "/// eglGetProcAddress's desktop-only names (sorted): see gen_es_guards in tools/gen_gl.py.",
          "pub(crate) static ES_GUARDS: [(&str, super::ext_gen::Proc); %d] = [" % len(names)]
    for n in names:
        L.append("    (\"%s\", super::ext_gen::Proc(es_guard_%s as *const ())),"  % (n, n))
    L.append("];")
    return "\n".join(L) + "\n"


# ------------------------------------------------------------------------------ main

def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--registry", default=DEFAULT_REGISTRY, help="path of gl.xml")
    ap.add_argument("--glx-registry", default=DEFAULT_GLX_REGISTRY, help="path of glx.xml")
    ap.add_argument("--osmesa-list", default=DEFAULT_OSMESA, help="path of osmesa-functions.txt")
    ap.add_argument("--glext-version", help="GL_GLEXT_VERSION for a registry copy not known here")
    args = ap.parse_args()
    for path in (args.registry, args.glx_registry, args.osmesa_list):
        if not os.path.isfile(path):
            sys.exit("error: %s not found (see --help for the options naming the inputs)" % path)
    with open(args.registry, "rb") as fh:
        digest = hashlib.sha256(fh.read()).hexdigest()
    glext_version = args.glext_version or KNOWN_GLEXT_VERSIONS.get(digest)
    if not glext_version:
        sys.exit("error: unknown gl.xml (sha256 %s); pass --glext-version YYYYMMDD" % digest)
    reg = Registry(args.registry)
    write(os.path.join(REPO, "include", "GL", "gl.h"), gen_gl_h(reg))
    write(os.path.join(REPO, "include", "GL", "glext.h"), gen_glext_h(reg, glext_version))
    write(os.path.join(REPO, "include", "GL", "osmesa.h"), gen_osmesa_h(args.osmesa_list))
    write(os.path.join(REPO, "src", "gl", "enums.rs"), gen_enums_rs(reg))
    write(os.path.join(REPO, "src", "capi", "attrib_gen.rs"), gen_attrib_rs(reg))
    ext_text, gles_text = gen_ext_rs(reg, args.glx_registry)
    write(os.path.join(REPO, "src", "capi", "ext_gen.rs"), ext_text)
    write(os.path.join(REPO, "src", "capi", "gles1_gen.rs"), gles_text)


if __name__ == "__main__":
    main()
