/* Trimmed NURBS surfaces whose single trimming loop SGI's GLU triangulates
 * whole (its monotone-polygon triangulation over the loop's own grid),
 * lit, with GL_AUTO_NORMAL: the Red Book's hill trimmed to a disc by a
 * rational NURBS circle (GLU_MAP1_TRIM_3) and to a piecewise-linear
 * hexagon, under path length and domain distance sampling. */
#include "../common.h"
#include "nurbs_hill.h"

/* The hill trimmed to one counter-clockwise loop: a circle of radius 0.42
 * (shape 0) or a hexagon (shape 1). */
static void trimmed_hill(GLUnurbs *nb, int shape)
{
    static GLfloat circle[9][3];
    static GLfloat circle_knots[12] = {0, 0, 0, 1, 1, 2, 2, 3, 3, 4, 4, 4};
    static GLfloat hexagon[7][2] = {{0.4f, 0.08f}, {0.75f, 0.15f}, {0.93f, 0.5f}, {0.66f, 0.9f},
                                    {0.3f, 0.82f}, {0.1f, 0.45f}, {0.4f, 0.08f}};
    int i;

    for (i = 0; i < 9; i++) {
        static const float dx[9] = {1, 1, 0, -1, -1, -1, 0, 1, 1};
        static const float dy[9] = {0, 1, 1, 1, 0, -1, -1, -1, 0};
        float w = (i % 2) ? 0.70710678f : 1.0f;
        circle[i][0] = (0.5f + 0.42f * dx[i]) * w;
        circle[i][1] = (0.5f + 0.42f * dy[i]) * w;
        circle[i][2] = w;
    }
    gluBeginSurface(nb);
    gluNurbsSurface(nb, 8, knots, 8, knots, 4 * 3, 3, &ctl[0][0][0], 4, 4, GL_MAP2_VERTEX_3);
    gluBeginTrim(nb);
    if (shape == 0)
        gluNurbsCurve(nb, 12, circle_knots, 3, &circle[0][0], 3, GLU_MAP1_TRIM_3);
    else
        gluPwlCurve(nb, 7, &hexagon[0][0], 2, GLU_MAP1_TRIM_2);
    gluEndTrim(nb);
    gluEndSurface(nb);
}

int main(int argc, char **argv)
{
    static const GLfloat diffuse[4] = {0.3f, 0.7f, 0.5f, 1};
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
    trimmed_hill(nb, 0);
    panel(1, 1, 2, 2);
    trimmed_hill(nb, 1);

    gluNurbsProperty(nb, GLU_SAMPLING_METHOD, GLU_DOMAIN_DISTANCE);
    gluNurbsProperty(nb, GLU_U_STEP, 30);
    gluNurbsProperty(nb, GLU_V_STEP, 30);
    panel(0, 0, 2, 2);
    trimmed_hill(nb, 0);
    panel(1, 0, 2, 2);
    trimmed_hill(nb, 1);

    gluDeleteNurbsRenderer(nb);
    return end_test();
}
