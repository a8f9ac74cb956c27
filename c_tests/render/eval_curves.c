/* One-dimensional evaluators: a cubic Bézier curve drawn with glEvalMesh1
 * (GL_LINE and GL_POINT), with glEvalCoord1f in a line strip, a rational
 * curve (GL_MAP1_VERTEX_4) and a colour map (GL_MAP1_COLOR_4) whose
 * colours vary along the curve, and the same curve from a display list. */
#include "../common.h"

int main(int argc, char **argv)
{
    static const GLfloat cubic[4][3] = {{-0.9f, -0.8f, 0}, {-0.4f, 0.9f, 0}, {0.3f, -0.9f, 0}, {0.9f, 0.7f, 0}};
    static const GLfloat rational[3][4] = {{-0.9f, 0, 0, 1}, {0, 0.9f, 0, 0.5f}, {0.9f, 0, 0, 1}};
    static const GLfloat colors[3][4] = {{1, 0, 0, 1}, {0, 1, 0, 1}, {0.2f, 0.4f, 1, 1}};
    GLuint list;
    int i;

    begin_test(argc, argv, 128, 128);
    glClear(GL_COLOR_BUFFER_BIT);
    glShadeModel(GL_SMOOTH);

    glMap1f(GL_MAP1_VERTEX_3, 0, 1, 3, 4, &cubic[0][0]);
    glEnable(GL_MAP1_VERTEX_3);
    glMap1f(GL_MAP1_COLOR_4, 0, 1, 4, 3, &colors[0][0]);

    /* Bottom left: the mesh as a line strip, white. */
    panel(0, 0, 2, 2);
    glColor3f(1, 1, 1);
    glMapGrid1f(30, 0, 1);
    glEvalMesh1(GL_LINE, 0, 30);

    /* Bottom right: coloured by the colour map, points every 1/12. */
    panel(1, 0, 2, 2);
    glEnable(GL_MAP1_COLOR_4);
    glPointSize(3);
    glMapGrid1f(12, 0, 1);
    glEvalMesh1(GL_POINT, 0, 12);
    glEvalMesh1(GL_LINE, 2, 10);
    glDisable(GL_MAP1_COLOR_4);

    /* Top left: glEvalCoord1f over a domain of [2, 6], and glEvalPoint1. */
    panel(0, 1, 2, 2);
    glMap1f(GL_MAP1_VERTEX_3, 2, 6, 3, 4, &cubic[0][0]);
    glColor3f(1, 0.8f, 0.2f);
    glBegin(GL_LINE_STRIP);
    for (i = 0; i <= 40; i++)
        glEvalCoord1f(2 + 4 * i / 40.0f);
    glEnd();
    glMapGrid1d(8, 2, 6);
    glColor3f(0.3f, 1, 1);
    glBegin(GL_POINTS);
    for (i = 0; i <= 8; i++)
        glEvalPoint1(i);
    glEnd();

    /* Top right: a rational curve (a circular arc's conic), from a list. */
    panel(1, 1, 2, 2);
    list = glGenLists(1);
    glNewList(list, GL_COMPILE);
    glMap1f(GL_MAP1_VERTEX_4, 0, 1, 4, 3, &rational[0][0]);
    glEnable(GL_MAP1_VERTEX_4);
    glMapGrid1f(24, 0, 1);
    glEvalMesh1(GL_LINE, 0, 24);
    glEndList();
    glColor3f(1, 0.4f, 0.8f);
    glCallList(list);
    glDisable(GL_MAP1_VERTEX_4);
    return end_test();
}
