/* GLU_OUTLINE_PATCH in renderer mode: the Red Book's hill (one patch) with
 * a hole bounded by a NURBS curve and a line, a disc trimmed by a rational
 * NURBS circle with a square hole, and an untrimmed surface of three
 * patches; SGI draws the sampled patch borders and trimming arcs as line
 * strips. */
#include "../common.h"

static GLfloat ctl[4][4][3];
static GLfloat wide[6][4][3];
static GLfloat knots[8] = {0, 0, 0, 0, 1, 1, 1, 1};
static GLfloat knots6[10] = {0, 0, 0, 0, 1, 3, 4, 4, 4, 4};

static void trimmed(GLUnurbs *nb, int disc)
{
    static GLfloat edge[5][2] = {{0, 0}, {1, 0}, {1, 1}, {0, 1}, {0, 0}};
    static GLfloat arch[4][2] = {{0.25f, 0.5f}, {0.25f, 0.75f}, {0.75f, 0.75f}, {0.75f, 0.5f}};
    static GLfloat vee[3][2] = {{0.75f, 0.5f}, {0.5f, 0.25f}, {0.25f, 0.5f}};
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
    GLUnurbs *nb;
    int u, v;

    for (u = 0; u < 4; u++)
        for (v = 0; v < 4; v++) {
            ctl[u][v][0] = 2.0f * ((GLfloat)u - 1.5f);
            ctl[u][v][1] = 2.0f * ((GLfloat)v - 1.5f);
            ctl[u][v][2] = ((u == 1 || u == 2) && (v == 1 || v == 2)) ? 3.0f : -3.0f;
        }
    for (u = 0; u < 6; u++)
        for (v = 0; v < 4; v++) {
            wide[u][v][0] = (GLfloat)u * 1.2f - 3.0f;
            wide[u][v][1] = 2.0f * ((GLfloat)v - 1.5f);
            wide[u][v][2] = (GLfloat)((u * 7 + v * 3) % 5) - 2.0f;
        }

    begin_test(argc, argv, 128, 128);
    glClearColor(0.1f, 0.1f, 0.2f, 1);
    glClear(GL_COLOR_BUFFER_BIT);
    glColor3f(1.0f, 0.85f, 0.4f);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    gluPerspective(45, 1, 3, 8);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glTranslatef(0, 0, -5);
    glRotatef(330, 1, 0, 0);
    glScalef(0.45f, 0.45f, 0.45f);

    nb = gluNewNurbsRenderer();
    gluNurbsProperty(nb, GLU_DISPLAY_MODE, GLU_OUTLINE_PATCH);
    gluNurbsProperty(nb, GLU_SAMPLING_TOLERANCE, 4);

    panel(0, 1, 2, 2);
    trimmed(nb, 0);
    panel(1, 1, 2, 2);
    trimmed(nb, 1);
    panel(0, 0, 2, 2);
    gluBeginSurface(nb);
    gluNurbsSurface(nb, 10, knots6, 8, knots, 4 * 3, 3, &wide[0][0][0], 4, 4, GL_MAP2_VERTEX_3);
    gluEndSurface(nb);

    panel(1, 0, 2, 2);
    gluNurbsProperty(nb, GLU_SAMPLING_METHOD, GLU_PARAMETRIC_ERROR);
    gluNurbsProperty(nb, GLU_PARAMETRIC_TOLERANCE, 0.05f);
    trimmed(nb, 1);

    gluDeleteNurbsRenderer(nb);
    return end_test();
}
