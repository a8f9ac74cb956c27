/* GLU NURBS misuse that must not crash: null and deleted objects, an
 * oversized knot count, callbacks that call back into the same object
 * (ignored while it is drawing) or delete it, and a very fine tolerance
 * (the step counts of curves and of trimming curves are capped). Prints
 * one line per case. */
#include "../common.h"

#ifndef CALLBACK
#define CALLBACK
#endif

static GLUnurbs *nb;
static int vertices, errors;
static GLfloat knots[8] = {0, 0, 0, 0, 1, 1, 1, 1};
static GLfloat points[4][3] = {{0, 0, 0}, {1, 1, 0}, {2, -1, 0}, {3, 0, 0}};

static void CALLBACK count_vertex(GLfloat *p) { (void)p; vertices++; }
static void CALLBACK count_error(GLenum e) { (void)e; errors++; }
static void CALLBACK reenter(GLfloat *p)
{
    (void)p;
    vertices++;
    gluNurbsProperty(nb, GLU_SAMPLING_TOLERANCE, 1);
    gluBeginCurve(nb);
    gluDeleteNurbsRenderer(nb);
}

static void curve(void)
{
    gluBeginCurve(nb);
    gluNurbsCurve(nb, 8, knots, 3, &points[0][0], 4, GL_MAP1_VERTEX_3);
    gluEndCurve(nb);
}

int main(void)
{
    GLfloat f = -1;
    begin_state_test();

    gluBeginCurve(NULL);
    gluNurbsCurve(NULL, 8, knots, 3, &points[0][0], 4, GL_MAP1_VERTEX_3);
    gluEndSurface(NULL);
    gluNurbsProperty(NULL, GLU_U_STEP, 3);
    gluGetNurbsProperty(NULL, GLU_U_STEP, &f);
    gluNurbsCallback(NULL, GLU_NURBS_ERROR, NULL);
    gluDeleteNurbsRenderer(NULL);
    printf("nulls ok %g\n", f);

    nb = gluNewNurbsRenderer();
    gluNurbsProperty(nb, GLU_NURBS_MODE, GLU_NURBS_TESSELLATOR);
    gluNurbsCallback(nb, GLU_NURBS_ERROR, (_GLUfuncptr)count_error);
    gluNurbsCallback(nb, GLU_NURBS_VERTEX, (_GLUfuncptr)count_vertex);
    gluNurbsCurve(nb, 1 << 30, knots, 3, &points[0][0], 4, GL_MAP1_VERTEX_3);
    gluNurbsCurve(nb, 8, NULL, 3, &points[0][0], 4, GL_MAP1_VERTEX_3);
    gluGetNurbsProperty(nb, GLU_U_STEP, NULL);
    printf("bad arguments: %d errors, %d vertices\n", errors, vertices);

    gluNurbsProperty(nb, GLU_SAMPLING_TOLERANCE, 1e-30f);
    gluNurbsProperty(nb, GLU_U_STEP, 1e30f);
    vertices = 0;
    curve();
    printf("tiny tolerance: %s\n", vertices > 0 && vertices < 5000000 ? "bounded" : "unbounded");
    {
        /* The trimming curves' samples are capped too. */
        static GLfloat edge[5][2] = {{0, 0}, {1, 0}, {1, 1}, {0, 1}, {0, 0}};
        static GLfloat arch[4][2] = {{0.2f, 0.5f}, {0.3f, 0.9f}, {0.7f, 0.9f}, {0.8f, 0.5f}};
        static GLfloat close[2][2] = {{0.8f, 0.5f}, {0.2f, 0.5f}};
        static GLfloat flat[2][2][3] = {{{0, 0, 0}, {0, 1, 0}}, {{1, 0, 0}, {1, 1, 0}}};
        static GLfloat l_knots[4] = {0, 0, 1, 1};
        gluNurbsProperty(nb, GLU_DISPLAY_MODE, GLU_OUTLINE_PATCH);
        vertices = 0;
        gluBeginSurface(nb);
        gluNurbsSurface(nb, 4, l_knots, 4, l_knots, 6, 3, &flat[0][0][0], 2, 2, GL_MAP2_VERTEX_3);
        gluBeginTrim(nb);
        gluPwlCurve(nb, 5, &edge[0][0], 2, GLU_MAP1_TRIM_2);
        gluEndTrim(nb);
        gluBeginTrim(nb);
        gluNurbsCurve(nb, 8, knots, 2, &arch[0][0], 4, GLU_MAP1_TRIM_2);
        gluPwlCurve(nb, 2, &close[0][0], 2, GLU_MAP1_TRIM_2);
        gluEndTrim(nb);
        gluEndSurface(nb);
        gluNurbsProperty(nb, GLU_DISPLAY_MODE, GLU_FILL);
        printf("tiny tolerance, trimming curves: %s\n", vertices > 0 && vertices < 5000000 ? "bounded" : "unbounded");
    }

    gluNurbsProperty(nb, GLU_SAMPLING_METHOD, GLU_DOMAIN_DISTANCE);
    gluNurbsProperty(nb, GLU_U_STEP, 4);
    gluNurbsCallback(nb, GLU_NURBS_VERTEX, (_GLUfuncptr)reenter);
    vertices = 0;
    curve();
    printf("re-entry: %d vertices\n", vertices);
    gluGetNurbsProperty(nb, GLU_SAMPLING_TOLERANCE, &f);
    printf("tolerance unchanged: %g\n", f);

    gluDeleteNurbsRenderer(nb);
    gluBeginCurve(nb); /* deleted: ignored */
    printf("done\n");
    return 0;
}
