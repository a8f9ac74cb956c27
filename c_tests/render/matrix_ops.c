/* Matrix operations: a little solar system built with glPushMatrix and
 * glPopMatrix, glRotatef about a tilted axis, glTranslated, glScalef with a
 * negative factor, glMultMatrixf (a shear), glLoadMatrixd, and
 * glLoadTransposeMatrixf (the same shear, given row by row). */
#include "../common.h"

static void square(float r, float g, float b)
{
    glColor3f(r, g, b);
    glBegin(GL_QUADS);
    glVertex2f(-1, -1);
    glVertex2f(1, -1);
    glVertex2f(1, 1);
    glVertex2f(-1, 1);
    glEnd();
    glColor3f(1, 1, 1); /* a marker in one corner shows orientation */
    glBegin(GL_TRIANGLES);
    glVertex2f(0.4f, 0.4f);
    glVertex2f(1, 0.4f);
    glVertex2f(1, 1);
    glEnd();
}

int main(int argc, char **argv)
{
    /* Column-major: x' = x + 0.5 y. */
    GLfloat shear[16] = {1, 0, 0, 0, 0.5f, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1};
    GLfloat shear_rows[16] = {1, 0.5f, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1};
    GLdouble place[16] = {0.15, 0, 0, 0, 0, 0.15, 0, 0, 0, 0, 0.15, 0, -0.7, -0.7, 0, 1};
    begin_test(argc, argv, 128, 128);
    glClear(GL_COLOR_BUFFER_BIT);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(-1, 1, -1, 1, -2, 2);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();

    glPushMatrix(); /* sun */
    glTranslated(0.2, 0.2, 0);
    glRotatef(20, 0, 0, 1);
    glPushMatrix();
    glScalef(0.2f, 0.2f, 1);
    square(1, 0.8f, 0);
    glPopMatrix();
    glRotatef(60, 0, 0, 1); /* planet */
    glTranslatef(0.55f, 0, 0);
    glPushMatrix();
    glScalef(0.1f, 0.1f, 1);
    square(0, 0.4f, 1);
    glPopMatrix();
    glRotatef(-120, 0, 0, 1); /* moon */
    glTranslatef(0.2f, 0, 0);
    glScalef(0.05f, -0.05f, 1); /* mirrored */
    square(0.7f, 0.7f, 0.7f);
    glPopMatrix();

    glPushMatrix(); /* rotation about a tilted axis */
    glTranslatef(-0.6f, 0.6f, 0);
    glRotatef(50, 1, 1, 1);
    glScalef(0.25f, 0.25f, 0.25f);
    square(1, 0, 0);
    glPopMatrix();

    glPushMatrix(); /* glMultMatrixf */
    glTranslatef(0.6f, -0.6f, 0);
    glMultMatrixf(shear);
    glScalef(0.2f, 0.2f, 1);
    square(0, 1, 0);
    glPopMatrix();

    glPushMatrix(); /* glLoadTransposeMatrixf: the same shear, then placed */
    glLoadTransposeMatrixf(shear_rows);
    glTranslatef(0.6f, -0.1f, 0);
    glScalef(0.15f, 0.15f, 1);
    square(0, 1, 1);
    glPopMatrix();

    glPushMatrix(); /* glLoadMatrixd replaces everything */
    glTranslatef(5, 5, 0);
    glLoadMatrixd(place);
    square(1, 0, 1);
    glPopMatrix();
    return end_test();
}
