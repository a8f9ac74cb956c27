/* Display lists: a lit gear-like ring compiled once (GL_COMPILE) and called
 * three times with different transforms and materials; a second list nests
 * a call to the first; a GL_COMPILE_AND_EXECUTE list draws while compiling;
 * glCallLists with a list base and several name types. */
#include "../common.h"

static void ring(int teeth)
{
    int i;
    glBegin(GL_QUAD_STRIP);
    for (i = 0; i <= teeth * 2; i++) {
        double a = 2 * M_PI * i / (teeth * 2);
        double r = (i & 1) ? 0.8 : 0.65;
        glNormal3f((float)cos(a), (float)sin(a), 0.4f);
        glVertex3f((float)(r * cos(a)), (float)(r * sin(a)), 0.1f);
        glVertex3f((float)(0.4 * cos(a)), (float)(0.4 * sin(a)), 0.1f);
    }
    glEnd();
}

int main(int argc, char **argv)
{
    GLfloat pos[] = {1, 1, 2, 0}, red[] = {0.8f, 0.1f, 0.1f, 1}, green[] = {0.1f, 0.7f, 0.2f, 1};
    GLfloat blue[] = {0.2f, 0.2f, 0.9f, 1}, white[] = {1, 1, 1, 1};
    GLuint base, gear, nested;
    GLubyte ub[2] = {0, 1};
    GLshort sh[2] = {1, 0};
    GLubyte two[4] = {0, 0, 0, 1}; /* GL_2_BYTES: names 0 and 1 */
    begin_test(argc, argv, 128, 128);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glEnable(GL_DEPTH_TEST);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glLightfv(GL_LIGHT0, GL_POSITION, pos);
    glMaterialfv(GL_FRONT, GL_SPECULAR, white);
    glMaterialf(GL_FRONT, GL_SHININESS, 30);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(-2, 2, -2, 2, -2, 2);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();

    base = glGenLists(3);
    gear = base;
    nested = base + 1;
    glNewList(gear, GL_COMPILE);
    ring(12);
    glEndList();
    glNewList(nested, GL_COMPILE);
    glPushMatrix();
    glRotatef(15, 0, 0, 1);
    glCallList(gear);
    glPopMatrix();
    glEndList();

    glPushMatrix();
    glTranslatef(-1, 1, 0);
    glMaterialfv(GL_FRONT, GL_AMBIENT_AND_DIFFUSE, red);
    glCallList(gear);
    glPopMatrix();

    glPushMatrix();
    glTranslatef(1, 1, 0);
    glMaterialfv(GL_FRONT, GL_AMBIENT_AND_DIFFUSE, green);
    glCallList(nested);
    glPopMatrix();

    /* Drawn while compiled. */
    glNewList(base + 2, GL_COMPILE_AND_EXECUTE);
    glPushMatrix();
    glTranslatef(-1, -1, 0);
    glMaterialfv(GL_FRONT, GL_AMBIENT_AND_DIFFUSE, blue);
    ring(8);
    glPopMatrix();
    glEndList();

    /* glCallLists: names relative to the list base, of three types. */
    glListBase(base);
    glPushMatrix();
    glTranslatef(1, -1, 0);
    glScalef(0.5f, 0.5f, 0.5f);
    glCallLists(2, GL_UNSIGNED_BYTE, ub);
    glTranslatef(0.2f, 0.2f, 0);
    glCallLists(2, GL_SHORT, sh);
    glTranslatef(0.2f, 0.2f, 0);
    glCallLists(2, GL_2_BYTES, two);
    glPopMatrix();
    glListBase(0);
    return end_test();
}
