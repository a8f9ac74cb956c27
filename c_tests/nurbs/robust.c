/* GLU NURBS misuse that must not crash: null and deleted objects, an
 * oversized knot count, callbacks that call back into the same object
 * (ignored while it is drawing) or delete it, and a very fine tolerance
 * (the step counts of curves and of trimming curves are capped), and
 * degenerate convex trimming loops (tiny, a sliver, repeated points,
 * edges along the grid lines, many points) whose triangles must stay
 * inside the loop, and loops SGI's subdivider cannot cut cleanly (self-
 * intersecting, open, leaving the domain, doubled, NaN, huge, hundreds of
 * holes). Prints one line per case. */
#include "../common.h"

#ifndef CALLBACK
#define CALLBACK
#endif

static GLUnurbs *nb;
static int vertices, errors;
static GLfloat knots[8] = {0, 0, 0, 0, 1, 1, 1, 1};
static GLfloat points[4][3] = {{0, 0, 0}, {1, 1, 0}, {2, -1, 0}, {3, 0, 0}};

static void CALLBACK count_vertex(GLfloat *p) { (void)p; vertices++; }
static float box[4]; /* u0, v0, u1, v1 of the current loop */
static int outside;
static void CALLBACK check_vertex(GLfloat *p)
{
    vertices++;
    if (p[0] < box[0] - 1e-4f || p[0] > box[2] + 1e-4f || p[1] < box[1] - 1e-4f || p[1] > box[3] + 1e-4f)
        outside++;
}

/* A flat unit patch trimmed to one loop of n points (closed here). */
static void convex_loop(GLUnurbs *n, int count, GLfloat (*pts)[2])
{
    static GLfloat l_knots[4] = {0, 0, 1, 1};
    static GLfloat flat[2][2][3] = {{{0, 0, 0}, {0, 1, 0}}, {{1, 0, 0}, {1, 1, 0}}};
    GLfloat loop[260][2];
    int i;
    box[0] = box[2] = pts[0][0];
    box[1] = box[3] = pts[0][1];
    for (i = 0; i < count; i++) {
        loop[i][0] = pts[i][0];
        loop[i][1] = pts[i][1];
        if (pts[i][0] < box[0]) box[0] = pts[i][0];
        if (pts[i][0] > box[2]) box[2] = pts[i][0];
        if (pts[i][1] < box[1]) box[1] = pts[i][1];
        if (pts[i][1] > box[3]) box[3] = pts[i][1];
    }
    loop[count][0] = pts[0][0];
    loop[count][1] = pts[0][1];
    gluBeginSurface(n);
    gluNurbsSurface(n, 4, l_knots, 4, l_knots, 6, 3, &flat[0][0][0], 2, 2, GL_MAP2_VERTEX_3);
    gluBeginTrim(n);
    gluPwlCurve(n, count + 1, &loop[0][0], 2, GLU_MAP1_TRIM_2);
    gluEndTrim(n);
    gluEndSurface(n);
}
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

    {
        static GLfloat tiny[3][2] = {{0.5f, 0.5f}, {0.5000005f, 0.5f}, {0.5f, 0.5000005f}};
        static GLfloat sliver[3][2] = {{0.2f, 0.5f}, {0.8f, 0.5000001f}, {0.5f, 0.5000002f}};
        static GLfloat repeated[7][2] = {{0.2f, 0.2f}, {0.2f, 0.2f}, {0.8f, 0.2f}, {0.8f, 0.2f},
                                         {0.8f, 0.8f}, {0.2f, 0.8f}, {0.2f, 0.8f}};
        static GLfloat on_grid[4][2] = {{0.25f, 0.25f}, {0.75f, 0.25f}, {0.75f, 0.75f}, {0.25f, 0.75f}};
        static GLfloat round[250][2];
        int i, lines = 0;
        for (i = 0; i < 250; i++) {
            round[i][0] = 0.5f + 0.45f * (float)cos(i * 6.2831853 / 250);
            round[i][1] = 0.5f + 0.45f * (float)sin(i * 6.2831853 / 250);
        }
        nb = gluNewNurbsRenderer();
        gluNurbsProperty(nb, GLU_NURBS_MODE, GLU_NURBS_TESSELLATOR);
        gluNurbsCallback(nb, GLU_NURBS_VERTEX, (_GLUfuncptr)check_vertex);
        gluNurbsProperty(nb, GLU_SAMPLING_METHOD, GLU_DOMAIN_DISTANCE);
        gluNurbsProperty(nb, GLU_U_STEP, 20);
        gluNurbsProperty(nb, GLU_V_STEP, 20);
        vertices = outside = 0;
        convex_loop(nb, 3, tiny);
        convex_loop(nb, 3, sliver);
        convex_loop(nb, 7, repeated);
        lines += vertices > 0;
        vertices = 0;
        convex_loop(nb, 4, on_grid);
        lines += vertices > 0;
        vertices = 0;
        convex_loop(nb, 250, round);
        lines += vertices > 0;
        printf("degenerate convex loops: %d drawn, %d vertices outside\n", lines, outside);
        gluDeleteNurbsRenderer(nb);
    }
    {
        /* Loops SGI's subdivider cannot cut cleanly: a figure eight, an
         * open loop, one leaving the domain, one along the border twice,
         * a NaN and a huge point, and many small holes (many cuts). */
        static GLfloat eight[5][2] = {{0.2f, 0.2f}, {0.8f, 0.8f}, {0.8f, 0.2f}, {0.2f, 0.8f}, {0.2f, 0.2f}};
        static GLfloat open[4][2] = {{0.2f, 0.2f}, {0.8f, 0.2f}, {0.8f, 0.8f}, {0.3f, 0.7f}};
        static GLfloat outside_loop[5][2] = {{-0.5f, 0.3f}, {1.5f, 0.3f}, {1.5f, 0.6f}, {-0.5f, 0.6f}, {-0.5f, 0.3f}};
        static GLfloat border[9][2] = {{0, 0}, {1, 0}, {1, 1}, {0, 1}, {0, 0}, {1, 0}, {1, 1}, {0, 1}, {0, 0}};
        static GLfloat bad[5][2] = {{0.2f, 0.2f}, {0.8f, 0.2f}, {0.8f, 0.8f}, {0.2f, 0.8f}, {0.2f, 0.2f}};
        static GLfloat edge[5][2] = {{0, 0}, {1, 0}, {1, 1}, {0, 1}, {0, 0}};
        static GLfloat l_knots[4] = {0, 0, 1, 1};
        static GLfloat flat[2][2][3] = {{{0, 0, 0}, {0, 1, 0}}, {{1, 0, 0}, {1, 1, 0}}};
        GLfloat (*loops[6])[2] = {eight, open, outside_loop, border, bad, bad};
        static const int counts[6] = {5, 4, 5, 9, 5, 5};
        int k, i, j;
        nb = gluNewNurbsRenderer();
        gluNurbsProperty(nb, GLU_NURBS_MODE, GLU_NURBS_TESSELLATOR);
        gluNurbsCallback(nb, GLU_NURBS_VERTEX, (_GLUfuncptr)count_vertex);
        gluNurbsCallback(nb, GLU_NURBS_ERROR, (_GLUfuncptr)count_error);
        gluNurbsProperty(nb, GLU_SAMPLING_METHOD, GLU_DOMAIN_DISTANCE);
        gluNurbsProperty(nb, GLU_U_STEP, 20);
        gluNurbsProperty(nb, GLU_V_STEP, 20);
        vertices = 0;
        for (k = 0; k < 6; k++) {
            if (k == 4) bad[2][0] = (GLfloat)sqrt(-1.0);
            if (k == 5) bad[2][0] = 1e30f;
            gluBeginSurface(nb);
            gluNurbsSurface(nb, 4, l_knots, 4, l_knots, 6, 3, &flat[0][0][0], 2, 2, GL_MAP2_VERTEX_3);
            gluBeginTrim(nb);
            gluPwlCurve(nb, counts[k], &loops[k][0][0], 2, GLU_MAP1_TRIM_2);
            gluEndTrim(nb);
            gluEndSurface(nb);
        }
        gluBeginSurface(nb);
        gluNurbsSurface(nb, 4, l_knots, 4, l_knots, 6, 3, &flat[0][0][0], 2, 2, GL_MAP2_VERTEX_3);
        gluBeginTrim(nb);
        gluPwlCurve(nb, 5, &edge[0][0], 2, GLU_MAP1_TRIM_2);
        gluEndTrim(nb);
        for (i = 0; i < 15; i++)
            for (j = 0; j < 15; j++) {
                GLfloat u = 0.03f + i * 0.064f, v = 0.03f + j * 0.064f;
                GLfloat hole[5][2] = {{u, v}, {u, v + 0.03f}, {u + 0.03f, v + 0.02f}, {u + 0.03f, v}, {u, v}};
                gluBeginTrim(nb);
                gluPwlCurve(nb, 5, &hole[0][0], 2, GLU_MAP1_TRIM_2);
                gluEndTrim(nb);
            }
        gluEndSurface(nb);
        printf("bad loops: %s\n", vertices > 0 && vertices < 5000000 ? "survived, bounded" : "unbounded or nothing drawn");
        gluDeleteNurbsRenderer(nb);
    }
    printf("done\n");
    return 0;
}
