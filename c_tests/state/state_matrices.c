/* Matrices and their stacks: the current matrix after each kind of call,
 * read as GL_*_MATRIX and GL_TRANSPOSE_*_MATRIX, stack depths through push
 * and pop, and independence of the three stacks. Computed entries are
 * printed to 4 decimals. */
#include "../common.h"

int main(void)
{
    GLfloat m[16] = {1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16};
    GLdouble md[16] = {2, 0, 0, 0, 0, 3, 0, 0, 0, 0, 4, 0, 5, 6, 7, 1};
    begin_state_test();
    glMatrixMode(GL_MODELVIEW);
    glLoadMatrixf(m);
    SHOW_GET(GL_MODELVIEW_MATRIX, 16);
    SHOW_GET(GL_TRANSPOSE_MODELVIEW_MATRIX, 16);
    glLoadTransposeMatrixf(m);
    SHOW_GET(GL_MODELVIEW_MATRIX, 16);
    glLoadMatrixd(md);
    glMultMatrixf(m);
    SHOW_GET(GL_MODELVIEW_MATRIX, 16);
    glLoadTransposeMatrixd(md);
    SHOW_GET(GL_MODELVIEW_MATRIX, 16);
    glLoadIdentity();
    glTranslatef(1, 2, 3);
    glScalef(2, -1, 0.5f);
    SHOW_GET(GL_MODELVIEW_MATRIX, 16);
    glLoadIdentity();
    glRotatef(90, 0, 0, 1);
    SHOW_GET_APPROX(GL_MODELVIEW_MATRIX, 16);
    glLoadIdentity();
    glRotated(33, 1, 2, 3); /* unnormalised axis */
    SHOW_GET_APPROX(GL_MODELVIEW_MATRIX, 16);
    glLoadIdentity();
    glRotatef(45, 0, 0, 0); /* zero axis */
    SHOW_GET_APPROX(GL_MODELVIEW_MATRIX, 16);
    show_error("glRotatef zero axis");
    glLoadIdentity();
    gluLookAt(1, 2, 3, 0, 0, 0, 0, 1, 0);
    SHOW_GET_APPROX(GL_MODELVIEW_MATRIX, 16);
    glLoadIdentity();
    gluLookAt(0, 0, 5, 0, 0, 0, 0, 0, 1); /* up parallel to the view direction */
    SHOW_GET_APPROX(GL_MODELVIEW_MATRIX, 16);

    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glFrustum(-1, 2, -3, 4, 1, 10);
    SHOW_GET_APPROX(GL_PROJECTION_MATRIX, 16);
    glLoadIdentity();
    glOrtho(-1, 3, -2, 6, -5, 15);
    SHOW_GET_APPROX(GL_PROJECTION_MATRIX, 16);
    SHOW_GET_APPROX(GL_TRANSPOSE_PROJECTION_MATRIX, 16);
    glLoadIdentity();
    gluPerspective(60, 1.5, 0.5, 50);
    SHOW_GET_APPROX(GL_PROJECTION_MATRIX, 16);
    glLoadIdentity();
    gluPerspective(60, 1.5, 2, 2); /* zNear == zFar: nothing happens */
    SHOW_GET_APPROX(GL_PROJECTION_MATRIX, 16);
    gluPerspective(60, 0, 1, 2); /* aspect 0: nothing happens */
    SHOW_GET_APPROX(GL_PROJECTION_MATRIX, 16);
    glLoadIdentity();
    gluOrtho2D(0, 640, 0, 480);
    SHOW_GET_APPROX(GL_PROJECTION_MATRIX, 16);
    show_error("projection");

    glMatrixMode(GL_TEXTURE);
    glTranslatef(0.5f, 0.25f, 0);
    SHOW_GET(GL_TEXTURE_MATRIX, 16);
    SHOW_GET(GL_TRANSPOSE_TEXTURE_MATRIX, 16);
    glPushMatrix();
    SHOW_GET(GL_TEXTURE_STACK_DEPTH, 1);
    glLoadIdentity();
    glPopMatrix();
    SHOW_GET(GL_TEXTURE_MATRIX, 16);

    /* Push copies the top; pop restores it; each stack on its own. */
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glTranslatef(1, 1, 1);
    glPushMatrix();
    SHOW_GET(GL_MODELVIEW_STACK_DEPTH, 1);
    SHOW_GET(GL_MODELVIEW_MATRIX, 16);
    glScalef(3, 3, 3);
    glPushMatrix();
    glPushMatrix();
    SHOW_GET(GL_MODELVIEW_STACK_DEPTH, 1);
    SHOW_GET(GL_PROJECTION_STACK_DEPTH, 1);
    glPopMatrix();
    glPopMatrix();
    SHOW_GET(GL_MODELVIEW_MATRIX, 16);
    glPopMatrix();
    SHOW_GET(GL_MODELVIEW_MATRIX, 16);
    SHOW_GET(GL_MODELVIEW_STACK_DEPTH, 1);
    return end_state_test();
}
