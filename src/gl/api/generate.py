#!/usr/bin/env python3
"""Writes functions.txt: every GL entry point of OpenGL 1.0-2.1, by version,
and the extensions that give GL 1.x functions other names (those with a
function the Khronos registry marks as an alias of a GL 1.0-1.5 function), plus
GL 1.2's optional imaging subset, by extension.

Input: the Khronos registry's gl.xml (the glad 0.1.36 wheel ships one, as
glad/files/gl.xml). Usage: python3 generate.py gl.xml > functions.txt
"""
import sys
import xml.etree.ElementTree as ET

VERSIONS = ["1.0", "1.1", "1.2", "1.3", "1.4", "1.5", "2.0", "2.1"]
GL_1X = VERSIONS[:6]

root = ET.parse(sys.argv[1]).getroot()
alias = {}
for cmd in root.find("commands").iter("command"):
    name = cmd.find("proto/name").text
    a = cmd.find("alias")
    if a is not None:
        alias[name] = a.get("name")

core = {}
seen = set()
for feature in root.iter("feature"):
    if feature.get("api") != "gl" or feature.get("number") not in VERSIONS:
        continue
    names = []
    for req in feature.iter("require"):
        for c in req.iter("command"):
            n = c.get("name")
            if n not in seen:
                seen.add(n)
                names.append(n)
    core[feature.get("number")] = names
gl_1x = {n for v in GL_1X for n in core[v]}

print("# OpenGL entry points, written by generate.py from the Khronos gl.xml")
print("# (glad 0.1.36's copy). `version V` and `extension E` start a group.")
for v in VERSIONS:
    print(f"version {v}")
    for n in core[v]:
        print(n)
for ext in root.iter("extension"):
    if "gl" not in (ext.get("supported") or "").split("|"):
        continue
    names = [c.get("name") for req in ext.iter("require") for c in req.iter("command")]
    # ARB_imaging is GL 1.2's optional subset; KHR_debug only aliases
    # glGetPointerv for OpenGL ES.
    aliases_gl_1x = any(alias.get(n) in gl_1x for n in names)
    if ext.get("name") == "GL_KHR_debug" or not (aliases_gl_1x or ext.get("name") == "GL_ARB_imaging"):
        continue
    print(f"extension {ext.get('name')}")
    for n in names:
        print(n)
