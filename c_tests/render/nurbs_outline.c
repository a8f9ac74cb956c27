/* GLU_OUTLINE_PATCH in renderer mode: the Red Book's hill (one patch) with
 * a hole bounded by a NURBS curve and a line, a disc trimmed by a rational
 * NURBS circle with a square hole, and an untrimmed surface of three
 * patches; SGI draws the sampled patch borders and trimming arcs as line
 * strips. */
#include "../common.h"
#include "nurbs_hill.h"

static GLfloat wide[6][4][3];
static GLfloat knots6[10] = {0, 0, 0, 0, 1, 3, 4, 4, 4, 4};

int main(int argc, char **argv)
{
    GLUnurbs *nb;
    int u, v;

    make_hill();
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
    hill(nb, 0);
    panel(1, 1, 2, 2);
    hill(nb, 1);
    panel(0, 0, 2, 2);
    gluBeginSurface(nb);
    gluNurbsSurface(nb, 10, knots6, 8, knots, 4 * 3, 3, &wide[0][0][0], 4, 4, GL_MAP2_VERTEX_3);
    gluEndSurface(nb);

    panel(1, 0, 2, 2);
    gluNurbsProperty(nb, GLU_SAMPLING_METHOD, GLU_PARAMETRIC_ERROR);
    gluNurbsProperty(nb, GLU_PARAMETRIC_TOLERANCE, 0.05f);
    hill(nb, 1);

    gluDeleteNurbsRenderer(nb);
    return end_test();
}
