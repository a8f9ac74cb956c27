/* Trimmed NURBS surfaces, lit: the Red Book's hill with a hole bounded by
 * a NURBS trimming curve and a piecewise-linear one (GLU_MAP1_TRIM_2), and
 * a surface trimmed to a disc by a rational NURBS circle (GLU_MAP1_TRIM_3)
 * with a square hole. */
#include "../common.h"
#include "nurbs_hill.h"

int main(int argc, char **argv)
{
    static const GLfloat diffuse[4] = {0.8f, 0.6f, 0.3f, 1};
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
