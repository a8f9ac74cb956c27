/* The Red Book's hill (a bicubic Bezier patch, GL_MAP2_VERTEX_3) and the
 * two ways nurbs_trimmed.c and nurbs_outline.c trim it. */
#ifndef SOFTGL_C_TESTS_NURBS_HILL_H
#define SOFTGL_C_TESTS_NURBS_HILL_H

static GLfloat ctl[4][4][3];
static GLfloat knots[8] = {0, 0, 0, 0, 1, 1, 1, 1};

/* The hill's control points: a square of side 6 with its middle four
 * points raised. */
static void make_hill(void)
{
    int u, v;

    for (u = 0; u < 4; u++)
        for (v = 0; v < 4; v++) {
            ctl[u][v][0] = 2.0f * ((GLfloat)u - 1.5f);
            ctl[u][v][1] = 2.0f * ((GLfloat)v - 1.5f);
            ctl[u][v][2] = ((u == 1 || u == 2) && (v == 1 || v == 2)) ? 3.0f : -3.0f;
        }
}

/* The hill with a hole bounded by a NURBS arch and a piecewise-linear vee
 * (disc 0), or trimmed to a disc by a rational NURBS circle with a square
 * hole (disc 1). */
static void hill(GLUnurbs *nb, int disc)
{
    static GLfloat edge[5][2] = {{0, 0}, {1, 0}, {1, 1}, {0, 1}, {0, 0}};
    static GLfloat arch[4][2] = {{0.25f, 0.5f}, {0.25f, 0.75f}, {0.75f, 0.75f}, {0.75f, 0.5f}};
    static GLfloat vee[3][2] = {{0.75f, 0.5f}, {0.5f, 0.25f}, {0.25f, 0.5f}};
    /* A circle of radius 0.45 about (0.5, 0.5): nine rational quadratic
     * control points (u w, v w, w), four arcs. */
    static GLfloat circle[9][3];
    static GLfloat circle_knots[12] = {0, 0, 0, 1, 1, 2, 2, 3, 3, 4, 4, 4};
    static GLfloat square[5][2] = {{0.4f, 0.4f}, {0.4f, 0.6f}, {0.6f, 0.6f}, {0.6f, 0.4f}, {0.4f, 0.4f}};
    int i;

    for (i = 0; i < 9; i++) {
        static const float dx[9] = {1, 1, 0, -1, -1, -1, 0, 1, 1};
        static const float dy[9] = {0, 1, 1, 1, 0, -1, -1, -1, 0};
        float w = (i % 2) ? 0.70710678f : 1.0f;
        circle[i][0] = (0.5f + 0.45f * dx[i]) * w;
        circle[i][1] = (0.5f + 0.45f * dy[i]) * w;
        circle[i][2] = w;
    }
    gluBeginSurface(nb);
    gluNurbsSurface(nb, 8, knots, 8, knots, 4 * 3, 3, &ctl[0][0][0], 4, 4, GL_MAP2_VERTEX_3);
    if (!disc) {
        gluBeginTrim(nb);
        gluPwlCurve(nb, 5, &edge[0][0], 2, GLU_MAP1_TRIM_2);
        gluEndTrim(nb);
        gluBeginTrim(nb);
        gluNurbsCurve(nb, 8, knots, 2, &arch[0][0], 4, GLU_MAP1_TRIM_2);
        gluPwlCurve(nb, 3, &vee[0][0], 2, GLU_MAP1_TRIM_2);
        gluEndTrim(nb);
    } else {
        gluBeginTrim(nb);
        gluNurbsCurve(nb, 12, circle_knots, 3, &circle[0][0], 3, GLU_MAP1_TRIM_3);
        gluEndTrim(nb);
        gluBeginTrim(nb);
        gluPwlCurve(nb, 5, &square[0][0], 2, GLU_MAP1_TRIM_2);
        gluEndTrim(nb);
    }
    gluEndSurface(nb);
}

#endif
