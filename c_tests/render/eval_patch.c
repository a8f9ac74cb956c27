/* Two-dimensional evaluators: a bicubic Bézier patch, lit with
 * GL_AUTO_NORMAL and filled by glEvalMesh2; the same patch as GL_LINE and
 * GL_POINT meshes; a patch with a colour map; and a rational patch
 * (GL_MAP2_VERTEX_4) with automatic normals. */
#include "../common.h"

static GLfloat ctrl[4][4][3];

int main(int argc, char **argv)
{
    static const GLfloat colors[2][2][4] = {{{1, 0, 0, 1}, {0, 1, 0, 1}}, {{0, 0, 1, 1}, {1, 1, 0, 1}}};
    static const GLfloat light_pos[4] = {1, 1, 2, 0};
    GLfloat rational[3][3][4];
    int i, j;

    for (i = 0; i < 4; i++)
        for (j = 0; j < 4; j++) {
            ctrl[i][j][0] = -0.8f + 0.533f * i;
            ctrl[i][j][1] = -0.8f + 0.533f * j;
            ctrl[i][j][2] = ((i == 1 || i == 2) && (j == 1 || j == 2)) ? 0.9f : -0.3f;
        }
    for (i = 0; i < 3; i++)
        for (j = 0; j < 3; j++) {
            GLfloat w = (i == 1 || j == 1) ? 0.6f : 1.0f;
            rational[i][j][0] = (-0.8f + 0.8f * i) * w;
            rational[i][j][1] = (-0.8f + 0.8f * j) * w;
            rational[i][j][2] = (i == 1 && j == 1) ? 0.8f * w : 0;
            rational[i][j][3] = w;
        }

    begin_test(argc, argv, 128, 128);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glEnable(GL_DEPTH_TEST);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(-1, 1, -1, 1, -2, 2);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glRotatef(-50, 1, 0, 0);
    glRotatef(20, 0, 0, 1);

    glMap2f(GL_MAP2_VERTEX_3, 0, 1, 12, 4, 0, 1, 3, 4, &ctrl[0][0][0]);
    glEnable(GL_MAP2_VERTEX_3);

    /* Bottom left: lit, filled, automatic normals. */
    panel(0, 0, 2, 2);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glLightfv(GL_LIGHT0, GL_POSITION, light_pos);
    glEnable(GL_AUTO_NORMAL);
    glEnable(GL_NORMALIZE);
    glMapGrid2f(10, 0, 1, 10, 0, 1);
    glEvalMesh2(GL_FILL, 0, 10, 0, 10);
    glDisable(GL_LIGHTING);

    /* Bottom right: the wire mesh and its points. */
    panel(1, 0, 2, 2);
    glColor3f(1, 1, 1);
    glMapGrid2f(8, 0, 1, 6, 0, 1);
    glEvalMesh2(GL_LINE, 0, 8, 0, 6);
    glColor3f(1, 0.3f, 0.3f);
    glPointSize(2);
    glEvalMesh2(GL_POINT, 0, 8, 0, 6);

    /* Top left: a colour map over the patch, part of the grid. */
    panel(0, 1, 2, 2);
    glMap2f(GL_MAP2_COLOR_4, 0, 1, 4, 2, 0, 1, 8, 2, &colors[0][0][0]);
    glEnable(GL_MAP2_COLOR_4);
    glMapGrid2f(12, 0, 1, 12, 0, 1);
    glEvalMesh2(GL_FILL, 2, 12, 0, 9);
    glDisable(GL_MAP2_COLOR_4);

    /* Top right: a rational patch, lit, from glEvalCoord2f strips. */
    panel(1, 1, 2, 2);
    glMap2f(GL_MAP2_VERTEX_4, 0, 1, 12, 3, 0, 1, 4, 3, &rational[0][0][0]);
    glEnable(GL_MAP2_VERTEX_4);
    glEnable(GL_LIGHTING);
    for (j = 0; j < 8; j++) {
        glBegin(GL_QUAD_STRIP);
        for (i = 0; i <= 8; i++) {
            glEvalCoord2f(i / 8.0f, j / 8.0f);
            glEvalCoord2f(i / 8.0f, (j + 1) / 8.0f);
        }
        glEnd();
    }
    return end_test();
}
