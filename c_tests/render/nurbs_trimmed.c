/* Trimmed NURBS surfaces, lit: the Red Book's hill with a hole bounded by
 * a NURBS trimming curve and a piecewise-linear one (GLU_MAP1_TRIM_2), and
 * a surface trimmed to a disc by a rational NURBS circle (GLU_MAP1_TRIM_3)
 * with a square hole. */
#include "../common.h"

static GLfloat ctl[4][4][3];
static GLfloat knots[8] = {0, 0, 0, 0, 1, 1, 1, 1};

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

int main(int argc, char **argv)
{
    static const GLfloat diffuse[4] = {0.8f, 0.6f, 0.3f, 1};
    static const GLfloat specular[4] = {1, 1, 1, 1};
    static const GLfloat light_pos[4] = {1, 1, 2, 0};
    GLUnurbs *nb;
    int u, v;

    for (u = 0; u < 4; u++)
        for (v = 0; v < 4; v++) {
            ctl[u][v][0] = 2.0f * ((GLfloat)u - 1.5f);
            ctl[u][v][1] = 2.0f * ((GLfloat)v - 1.5f);
            ctl[u][v][2] = ((u == 1 || u == 2) && (v == 1 || v == 2)) ? 3.0f : -3.0f;
        }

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
    hill(nb, 0);
    panel(1, 1, 2, 2);
    hill(nb, 1);

    gluNurbsProperty(nb, GLU_SAMPLING_METHOD, GLU_DOMAIN_DISTANCE);
    gluNurbsProperty(nb, GLU_U_STEP, 30);
    gluNurbsProperty(nb, GLU_V_STEP, 30);
    panel(0, 0, 2, 2);
    hill(nb, 0);
    panel(1, 0, 2, 2);
    hill(nb, 1);

    gluDeleteNurbsRenderer(nb);
    return end_test();
}
