#!/usr/bin/env python3
"""Writes src/abi/glext_ext.rs: the enumerants of every extension softgl
lists in GL_EXTENSIONS (src/gl/version.rs), with the names and values of the
system's /usr/include/GL/glext.h. Names gl.h or glext.rs already define are
left out (one definition each). Run from the crate root, then
`SOFTGL_BLESS=1 cargo test --test headers`."""
import re

# Extensions whose glext.h block has no enumerants of its own because they
# are the core names of a later version: those names, as the extension
# specification lists them.
CORE_NAMED = {
    "GL_ARB_depth_clamp": ["GL_DEPTH_CLAMP"],
    "GL_ARB_map_buffer_range": [
        "GL_MAP_READ_BIT",
        "GL_MAP_WRITE_BIT",
        "GL_MAP_INVALIDATE_RANGE_BIT",
        "GL_MAP_INVALIDATE_BUFFER_BIT",
        "GL_MAP_FLUSH_EXPLICIT_BIT",
        "GL_MAP_UNSYNCHRONIZED_BIT",
    ],
}

version = open("src/gl/version.rs").read()
listed = re.findall(r'^\s*"(GL_[A-Za-z0-9_]+)",', version.split("pub const EXTENSIONS")[1].split("];")[0], re.M)
system = open("/usr/include/GL/glext.h").read()
values = {}
for m in re.finditer(r"^#define (GL_[A-Za-z0-9_]+)\s+(0x[0-9A-Fa-f]+|\d+)\s*$", system, re.M):
    values.setdefault(m.group(1), m.group(2))
ours = set()
for f in ["src/abi/gl.rs", "src/abi/glext.rs"]:
    ours.update(re.findall(r"pub const (GL_[A-Za-z0-9_]+):", open(f).read()))

out = [
    "//! The enumerants of the extensions softgl lists in `GL_EXTENSIONS`",
    "//! (`crate::gl::version::EXTENSIONS`), by the names and values of Mesa's",
    "//! `GL/glext.h`; those `gl.h` or [`super::glext`] already define are not",
    "//! repeated. Written by `src/abi/glext_ext.py`.",
    "",
    "#![allow(non_upper_case_globals)]",
    "",
    "use super::types::GLenum;",
    "",
]
seen = set()
missing = []
macros = []
# gl.h defines GL_ARB_multitexture's macro itself.
gl_h_macros = set(re.findall(r"#define (GL_[A-Z0-9]+_[A-Za-z0-9_]+) 1$", open("include/GL/gl.h").read(), re.M))
for ext in listed:
    block = re.search(r"^#ifndef %s\n(.*?)^#endif /\* %s \*/" % (ext, ext), system, re.M | re.S)
    if block is None:
        # Mesa's glext.h does not know it (GL_EXT_texture_edge_clamp is the
        # SGIS extension's other name): no macro, as under the system header.
        missing.append(ext)
        continue
    if ext not in gl_h_macros:
        macros.append(ext)
    names = re.findall(r"^#define (GL_[A-Za-z0-9_]+)\s+\S+\s*$", block.group(1), re.M)
    names = [n for n in names if n != ext] + CORE_NAMED.get(ext, [])
    names = [n for n in names if n not in ours and n not in seen]
    if not names:
        continue
    out.append(f"// {ext}.")
    for n in names:
        seen.add(n)
        v = values[n]
        v = v if v.startswith("0x") else hex(int(v))
        out.append(f"pub const {n}: GLenum = {v};")
out.append("")
out.append("// The extensions' macros, `#define GL_EXT_foo 1`, for `#ifdef` guards.")
out.append("// Not in Mesa's glext.h, so not defined here either: %s." % ", ".join(missing))
for ext in macros:
    out.append(f"pub const {ext}: i32 = 1;")
open("src/abi/glext_ext.rs", "w").write("\n".join(out) + "\n")
print(len(seen), "enumerants")
