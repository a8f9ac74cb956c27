/* What the NURBS trace programs (trace.c, trimmed.c) share: the printing
 * tessellator-mode callbacks, a NURBS object in tessellator mode with the
 * basic ones set, the view, and the bicubic bump patch. Both programs are
 * built against SGI's GLU and softgl's, and their output compared line by
 * line (tests/nurbs.rs). */
#ifndef SOFTGL_C_TESTS_NURBS_TRACE_H
#define SOFTGL_C_TESTS_NURBS_TRACE_H

#include "../common.h"

#ifndef CALLBACK
#define CALLBACK
#endif

/* Rounds away the last bits of single-precision evaluation (and -0). */
static double r(double x) { return fabs(x) < 5e-4 ? 0.0 : x; }

static void CALLBACK cb_begin(GLenum m) { printf("  begin %u\n", m); }
static void CALLBACK cb_end(void) { printf("  end\n"); }
static void CALLBACK cb_vertex(GLfloat *p) { printf("    v %.3f %.3f %.3f\n", r(p[0]), r(p[1]), r(p[2])); }
static void CALLBACK cb_color(GLfloat *p) { printf("    c %.3f %.3f %.3f %.3f\n", r(p[0]), r(p[1]), r(p[2]), r(p[3])); }
static void CALLBACK cb_error(GLenum e) { printf("  error %u %s\n", e, (const char *)gluErrorString(e)); }

/* A NURBS object in tessellator mode printing errors, begins, ends and
 * vertices. */
static GLUnurbs *new_tessellator(void)
{
    GLUnurbs *n = gluNewNurbsRenderer();
    gluNurbsCallback(n, GLU_NURBS_ERROR, (_GLUfuncptr)cb_error);
    gluNurbsProperty(n, GLU_NURBS_MODE, GLU_NURBS_TESSELLATOR);
    gluNurbsCallback(n, GLU_NURBS_BEGIN, (_GLUfuncptr)cb_begin);
    gluNurbsCallback(n, GLU_NURBS_END, (_GLUfuncptr)cb_end);
    gluNurbsCallback(n, GLU_NURBS_VERTEX, (_GLUfuncptr)cb_vertex);
    return n;
}

static float patch[4][4][3];

/* The state context, a 400x300 orthographic view of (-1..4)², and the
 * bicubic patch over the unit grid with its middle four points raised. */
static void begin_trace(void)
{
    int i, j;

    begin_state_test();
    glViewport(0, 0, 400, 300);
    glMatrixMode(GL_PROJECTION);
    glOrtho(-1, 4, -1, 4, -10, 10);
    glMatrixMode(GL_MODELVIEW);
    for (i = 0; i < 4; i++)
        for (j = 0; j < 4; j++) {
            patch[i][j][0] = (float)i;
            patch[i][j][1] = (float)j;
            patch[i][j][2] = (i == 1 || i == 2) && (j == 1 || j == 2) ? 1.0f : 0.0f;
        }
}

#endif
