/* The Red Book's hill (a bicubic Bezier patch, GL_MAP2_VERTEX_3), the
 * two ways nurbs_trimmed.c and nurbs_outline.c trim it, and the lit view
 * nurbs_trimmed.c and nurbs_disc.c draw it in. */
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

/* A circle of radius r about (0.5, 0.5) in the domain: nine rational
 * quadratic control points (u w, v w, w), four arcs over circle_knots(). */
static void make_circle(GLfloat circle[9][3], float r)
{
    static const float dx[9] = {1, 1, 0, -1, -1, -1, 0, 1, 1};
    static const float dy[9] = {0, 1, 1, 1, 0, -1, -1, -1, 0};
    int i;

    for (i = 0; i < 9; i++) {
        float w = (i % 2) ? 0.70710678f : 1.0f;
        circle[i][0] = (0.5f + r * dx[i]) * w;
        circle[i][1] = (0.5f + r * dy[i]) * w;
        circle[i][2] = w;
    }
}

static GLfloat *circle_knots(void)
{
    static GLfloat k[12] = {0, 0, 0, 1, 1, 2, 2, 3, 3, 4, 4, 4};
    return k;
}

/* The hill with a hole bounded by a NURBS arch and a piecewise-linear vee
 * (disc 0), or trimmed to a disc by a rational NURBS circle with a square
 * hole (disc 1). */
static void hill(GLUnurbs *nb, int disc)
{
    static GLfloat edge[5][2] = {{0, 0}, {1, 0}, {1, 1}, {0, 1}, {0, 0}};
    static GLfloat arch[4][2] = {{0.25f, 0.5f}, {0.25f, 0.75f}, {0.75f, 0.75f}, {0.75f, 0.5f}};
    static GLfloat vee[3][2] = {{0.75f, 0.5f}, {0.5f, 0.25f}, {0.25f, 0.5f}};
    static GLfloat circle[9][3];
    static GLfloat square[5][2] = {{0.4f, 0.4f}, {0.4f, 0.6f}, {0.6f, 0.6f}, {0.6f, 0.4f}, {0.4f, 0.4f}};

    make_circle(circle, 0.45f);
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
        gluNurbsCurve(nb, 12, circle_knots(), 3, &circle[0][0], 3, GLU_MAP1_TRIM_3);
        gluEndTrim(nb);
        gluBeginTrim(nb);
        gluPwlCurve(nb, 5, &square[0][0], 2, GLU_MAP1_TRIM_2);
        gluEndTrim(nb);
    }
    gluEndSurface(nb);
}

/* The lit view of nurbs_trimmed.c and nurbs_disc.c: the hill in a
 * material of the given diffuse colour, lit from one side, drawn by
 * draw(nb, 0) on the left and draw(nb, 1) on the right, under path length
 * sampling (top) and domain distance sampling (bottom). */
static int lit_hills(int argc, char **argv, const GLfloat diffuse[4], void (*draw)(GLUnurbs *, int))
{
    static const GLfloat specular[4] = {1, 1, 1, 1};
    static const GLfloat light_pos[4] = {1, 1, 2, 0};
    GLUnurbs *nb;

    make_hill();

    begin_test(argc, argv, 128, 128);
    glClearColor(0.1f, 0.1f, 0.2f, 1);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glEnable(GL_DEPTH_TEST);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, GL_TRUE);
    glLightfv(GL_LIGHT0, GL_POSITION, light_pos);
    glMaterialfv(GL_FRONT_AND_BACK, GL_DIFFUSE, diffuse);
    glMaterialfv(GL_FRONT_AND_BACK, GL_SPECULAR, specular);
    glMaterialf(GL_FRONT_AND_BACK, GL_SHININESS, 40);
    glEnable(GL_AUTO_NORMAL);
    glEnable(GL_NORMALIZE);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    gluPerspective(45, 1, 3, 8);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glTranslatef(0, 0, -5);
    glRotatef(330, 1, 0, 0);
    glScalef(0.45f, 0.45f, 0.45f);

    nb = gluNewNurbsRenderer();
    gluNurbsProperty(nb, GLU_SAMPLING_TOLERANCE, 2);

    panel(0, 1, 2, 2);
    draw(nb, 0);
    panel(1, 1, 2, 2);
    draw(nb, 1);

    gluNurbsProperty(nb, GLU_SAMPLING_METHOD, GLU_DOMAIN_DISTANCE);
    gluNurbsProperty(nb, GLU_U_STEP, 30);
    gluNurbsProperty(nb, GLU_V_STEP, 30);
    panel(0, 0, 2, 2);
    draw(nb, 0);
    panel(1, 0, 2, 2);
    draw(nb, 1);

    gluDeleteNurbsRenderer(nb);
    return end_test();
}

#endif
