/* Vertex arrays: glDrawArrays over separate and interleaved arrays,
 * glDrawElements with each index type, glArrayElement between glBegin and
 * glEnd, and a glDrawElements compiled into a display list that keeps the
 * data it read even after the program changes its array. */
#include "../common.h"

static GLfloat pos[] = {-0.9f, -0.9f, -0.1f, -0.9f, -0.1f, -0.1f, -0.9f, -0.1f};
static GLubyte col[] = {255, 0, 0, 255, 0, 255, 0, 255, 0, 0, 255, 255, 255, 255, 0, 255};

int main(int argc, char **argv)
{
    /* T2F_C3F_V3F is not needed; C3F_V3F: colour then position. */
    GLfloat inter[] = {1, 0, 1, 0.1f, -0.9f, 0, 0, 1, 1, 0.9f, -0.9f, 0, 1, 1, 1, 0.5f, -0.1f, 0};
    GLdouble dpos[] = {0.1, 0.1, 0, 0.9, 0.1, 0, 0.9, 0.9, 0, 0.1, 0.9, 0};
    GLfloat ncol[] = {0.2f, 0.4f, 0.6f, 0.9f, 0.8f, 0.1f, 0.1f, 0.7f, 0.3f, 0.5f, 0.5f, 0.5f};
    GLubyte ub[] = {0, 1, 2, 0, 2, 3};
    GLushort us[] = {0, 1, 2};
    GLuint ui[] = {0, 2, 3};
    GLuint list;
    begin_test(argc, argv, 128, 128);
    glClear(GL_COLOR_BUFFER_BIT);
    glShadeModel(GL_SMOOTH);

    /* Separate arrays, quads from glDrawArrays.  Flat shading: Mesa's drivers
       split a quad along different diagonals, which only shows when smooth. */
    glShadeModel(GL_FLAT);
    glEnableClientState(GL_VERTEX_ARRAY);
    glEnableClientState(GL_COLOR_ARRAY);
    glVertexPointer(2, GL_FLOAT, 0, pos);
    glColorPointer(4, GL_UNSIGNED_BYTE, 0, col);
    glDrawArrays(GL_QUADS, 0, 4);
    glShadeModel(GL_SMOOTH);

    /* Interleaved colour + position. */
    glInterleavedArrays(GL_C3F_V3F, 0, inter);
    glDrawArrays(GL_TRIANGLES, 0, 3);

    /* Double positions, float colours with a stride, three index types. */
    glVertexPointer(3, GL_DOUBLE, 0, dpos);
    glColorPointer(3, GL_FLOAT, 0, ncol);
    glPushMatrix();
    glTranslatef(-1.0f, 0, 0);
    glDrawElements(GL_TRIANGLES, 6, GL_UNSIGNED_BYTE, ub);
    glTranslatef(0, 0, 0);
    glPopMatrix();
    glPushMatrix();
    glScalef(0.5f, 0.5f, 1);
    glTranslatef(0.9f, 0.9f, 0);
    glDrawElements(GL_TRIANGLES, 3, GL_UNSIGNED_SHORT, us);
    glDrawElements(GL_TRIANGLES, 3, GL_UNSIGNED_INT, ui);
    glPopMatrix();

    /* glArrayElement inside glBegin/glEnd, with a constant colour. */
    glDisableClientState(GL_COLOR_ARRAY);
    glColor3f(1, 1, 1);
    glPushMatrix();
    glTranslatef(0, -1.05f, 0);
    glScalef(0.3f, 0.3f, 1);
    glBegin(GL_LINE_LOOP);
    glArrayElement(0);
    glArrayElement(1);
    glArrayElement(2);
    glArrayElement(3);
    glEnd();
    glPopMatrix();

    /* A list keeps the data it compiled. */
    glEnableClientState(GL_COLOR_ARRAY);
    list = glGenLists(1);
    glNewList(list, GL_COMPILE);
    glDrawElements(GL_TRIANGLES, 3, GL_UNSIGNED_BYTE, ub);
    glEndList();
    ncol[0] = ncol[1] = ncol[2] = 0; /* changed after compiling: must not show */
    glPushMatrix();
    glTranslatef(-1.0f, -1.0f, 0);
    glScalef(0.9f, 0.9f, 1);
    glCallList(list);
    glPopMatrix();
    glDisableClientState(GL_VERTEX_ARRAY);
    glDisableClientState(GL_COLOR_ARRAY);
    return end_test();
}
