/* NURBS curves drawn by GLU: a cubic under the default sampling
 * (GLU_PATH_LENGTH, 50 pixels) and at 5 pixels, a rational quadratic
 * circle (GL_MAP1_VERTEX_4), a non-uniform cubic with a colour map, a
 * polyline of order 2, and the same cubic by GLU_DOMAIN_DISTANCE and by
 * GLU_PARAMETRIC_ERROR. */
#include "../common.h"

int main(int argc, char **argv)
{
    static GLfloat cubic_knots[8] = {0, 0, 0, 0, 1, 1, 1, 1};
    static GLfloat wave[4][3] = {{-0.9f, -0.6f, 0}, {-0.3f, 0.9f, 0}, {0.3f, -0.9f, 0}, {0.9f, 0.6f, 0}};
    static GLfloat spread_knots[11] = {0, 0, 0, 0, 0.3f, 1.1f, 1.6f, 3, 3, 3, 3};
    static GLfloat snake[7][3] = {{-0.9f, 0, 0},    {-0.6f, 0.8f, 0}, {-0.2f, -0.8f, 0}, {0.1f, 0.6f, 0},
                                  {0.4f, -0.6f, 0}, {0.7f, 0.7f, 0},  {0.9f, -0.2f, 0}};
    static GLfloat snake_colors[7][4] = {{1, 0, 0, 1}, {1, 1, 0, 1}, {0, 1, 0, 1}, {0, 1, 1, 1},
                                         {0, 0, 1, 1}, {1, 0, 1, 1}, {1, 1, 1, 1}};
    static GLfloat circle_knots[12] = {0, 0, 0, 1, 1, 2, 2, 3, 3, 4, 4, 4};
    static GLfloat circle[9][4];
    static GLfloat line_knots[7] = {0, 0, 1, 2, 3, 4, 4};
    static GLfloat zigzag[5][3] = {{-0.8f, -0.5f, 0}, {-0.4f, 0.5f, 0}, {0, -0.5f, 0}, {0.4f, 0.5f, 0}, {0.8f, -0.5f, 0}};
    GLUnurbs *nb;
    int i;

    for (i = 0; i < 9; i++) {
        static const float dx[9] = {1, 1, 0, -1, -1, -1, 0, 1, 1};
        static const float dy[9] = {0, 1, 1, 1, 0, -1, -1, -1, 0};
        float w = (i % 2) ? 0.70710678f : 1.0f;
        circle[i][0] = 0.8f * dx[i] * w;
        circle[i][1] = 0.8f * dy[i] * w;
        circle[i][2] = 0;
        circle[i][3] = w;
    }

    begin_test(argc, argv, 128, 128);
    glClear(GL_COLOR_BUFFER_BIT);
    nb = gluNewNurbsRenderer();

    panel(0, 2, 3, 3); /* the defaults */
    glColor3f(1, 1, 1);
    gluBeginCurve(nb);
    gluNurbsCurve(nb, 8, cubic_knots, 3, &wave[0][0], 4, GL_MAP1_VERTEX_3);
    gluEndCurve(nb);

    panel(1, 2, 3, 3); /* a finer tolerance */
    gluNurbsProperty(nb, GLU_SAMPLING_TOLERANCE, 5);
    gluBeginCurve(nb);
    gluNurbsCurve(nb, 8, cubic_knots, 3, &wave[0][0], 4, GL_MAP1_VERTEX_3);
    gluEndCurve(nb);

    panel(2, 2, 3, 3); /* a rational circle */
    glColor3f(1, 0.6f, 0.2f);
    gluBeginCurve(nb);
    gluNurbsCurve(nb, 12, circle_knots, 4, &circle[0][0], 3, GL_MAP1_VERTEX_4);
    gluEndCurve(nb);

    panel(0, 1, 3, 3); /* non-uniform, with a colour map */
    gluBeginCurve(nb);
    gluNurbsCurve(nb, 11, spread_knots, 4, &snake_colors[0][0], 4, GL_MAP1_COLOR_4);
    gluNurbsCurve(nb, 11, spread_knots, 3, &snake[0][0], 4, GL_MAP1_VERTEX_3);
    gluEndCurve(nb);

    panel(1, 1, 3, 3); /* order 2 */
    glColor3f(0.4f, 1, 0.4f);
    gluBeginCurve(nb);
    gluNurbsCurve(nb, 7, line_knots, 3, &zigzag[0][0], 2, GL_MAP1_VERTEX_3);
    gluEndCurve(nb);

    panel(2, 1, 3, 3); /* domain distance */
    glColor3f(0.5f, 0.7f, 1);
    gluNurbsProperty(nb, GLU_SAMPLING_METHOD, GLU_DOMAIN_DISTANCE);
    gluNurbsProperty(nb, GLU_U_STEP, 6);
    gluBeginCurve(nb);
    gluNurbsCurve(nb, 8, cubic_knots, 3, &wave[0][0], 4, GL_MAP1_VERTEX_3);
    gluEndCurve(nb);

    panel(0, 0, 3, 3); /* parametric error */
    glColor3f(1, 0.4f, 0.4f);
    gluNurbsProperty(nb, GLU_SAMPLING_METHOD, GLU_PARAMETRIC_ERROR);
    gluBeginCurve(nb);
    gluNurbsCurve(nb, 8, cubic_knots, 3, &wave[0][0], 4, GL_MAP1_VERTEX_3);
    gluEndCurve(nb);

    panel(1, 0, 3, 3); /* outside the view: culled */
    gluNurbsProperty(nb, GLU_CULLING, GL_TRUE);
    glTranslatef(5, 0, 0);
    gluBeginCurve(nb);
    gluNurbsCurve(nb, 8, cubic_knots, 3, &wave[0][0], 4, GL_MAP1_VERTEX_3);
    gluEndCurve(nb);

    gluDeleteNurbsRenderer(nb);
    return end_test();
}
