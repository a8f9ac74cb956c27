/* A lit bicubic NURBS surface (the Red Book's hill, GL_AUTO_NORMAL)
 * sampled by GLU_PATH_LENGTH, GLU_PARAMETRIC_ERROR and
 * GLU_DOMAIN_DISTANCE, and drawn as GLU_OUTLINE_POLYGON. The tolerances
 * are fine enough that the shape, not SGI's exact triangulation, decides
 * the picture. */
#include "../common.h"

static GLfloat ctl[4][4][3];
static GLfloat knots[8] = {0, 0, 0, 0, 1, 1, 1, 1};

static void draw(GLUnurbs *nb)
{
    gluBeginSurface(nb);
    gluNurbsSurface(nb, 8, knots, 8, knots, 4 * 3, 3, &ctl[0][0][0], 4, 4, GL_MAP2_VERTEX_3);
    gluEndSurface(nb);
}

int main(int argc, char **argv)
{
    static const GLfloat diffuse[4] = {0.7f, 0.7f, 0.7f, 1};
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
    glLightfv(GL_LIGHT0, GL_POSITION, light_pos);
    glMaterialfv(GL_FRONT_AND_BACK, GL_DIFFUSE, diffuse);
    glMaterialfv(GL_FRONT_AND_BACK, GL_SPECULAR, specular);
    glMaterialf(GL_FRONT_AND_BACK, GL_SHININESS, 60);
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

    panel(0, 1, 2, 2); /* path length */
    gluNurbsProperty(nb, GLU_SAMPLING_TOLERANCE, 2);
    draw(nb);

    panel(1, 1, 2, 2); /* parametric error */
    gluNurbsProperty(nb, GLU_SAMPLING_METHOD, GLU_PARAMETRIC_ERROR);
    gluNurbsProperty(nb, GLU_PARAMETRIC_TOLERANCE, 0.02f);
    draw(nb);

    panel(0, 0, 2, 2); /* domain distance */
    gluNurbsProperty(nb, GLU_SAMPLING_METHOD, GLU_DOMAIN_DISTANCE);
    gluNurbsProperty(nb, GLU_U_STEP, 12);
    gluNurbsProperty(nb, GLU_V_STEP, 9);
    draw(nb);

    panel(1, 0, 2, 2); /* the polygons' outlines */
    gluNurbsProperty(nb, GLU_U_STEP, 6);
    gluNurbsProperty(nb, GLU_V_STEP, 5);
    gluNurbsProperty(nb, GLU_DISPLAY_MODE, GLU_OUTLINE_POLYGON);
    draw(nb);

    gluDeleteNurbsRenderer(nb);
    return end_test();
}
