#!/bin/sh
# Renders the pictures in docs/images/ that show softgl's output:
# every example's main render (softgl demo --main-only) and the GLUT shapes
# and fonts of docs/shapes.md. Run from the source tree after a build; SOFTGL
# names the tool (default target/release/softgl).
#
# The heat maps diff-*.png come from `softgl report --out docs/report.md`,
# and trade.svg from `softgl-bench --trade --write docs/trade.md` (both
# documented in docs/diff.md and docs/trade.md; they take much longer).
set -eu
cd "$(dirname "$0")/../.."
softgl=${SOFTGL:-target/release/softgl}
"$softgl" demo --main-only --out docs/images
"$softgl" run c_tests/shapes/glut_shapes.c -o docs/images/glut_shapes.png
"$softgl" run c_tests/shapes/glut_text.c -o docs/images/glut_text.png
