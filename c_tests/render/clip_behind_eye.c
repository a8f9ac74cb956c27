/* Homogeneous clipping with w <= 0: vertices given with glVertex4f and
 * identity matrices. A triangle with one vertex at negative w is clipped to
 * its part with w > 0 (it does not wrap around through infinity); the same
 * triangle with every coordinate negated is the same triangle in projective
 * space but clips to the complementary part; a triangle with all w < 0 lies
 * outside the clip volume and draws nothing; a vertex with w = 0 is a point
 * at infinity. */
#include "../common.h"

int main(int argc, char **argv)
{
    begin_test(argc, argv, 128, 128);
    glClear(GL_COLOR_BUFFER_BIT);
    /* Left half: one vertex behind the eye. */
    glViewport(0, 0, 64, 128);
    glBegin(GL_TRIANGLES);
    glColor3f(1, 0, 0);
    glVertex4f(-0.5f, -0.5f, 0, 1);
    glColor3f(0, 1, 0);
    glVertex4f(0.5f, -0.5f, 0, 1);
    glColor3f(0, 0, 1);
    glVertex4f(0.1f, 0.2f, 0, -1);
    glEnd();
    /* Same, every coordinate negated: its w > 0 part is the rest of the plane. */
    glBegin(GL_TRIANGLES);
    glColor3f(0.6f, 0.6f, 0.6f);
    glVertex4f(0.5f, 0.5f, 0, -1);
    glVertex4f(-0.5f, 0.5f, 0, -1);
    glVertex4f(-0.1f, -0.2f, 0, 1);
    glEnd();
    /* All w < 0: nothing. */
    glBegin(GL_TRIANGLES);
    glColor3f(1, 1, 1);
    glVertex4f(0.3f, 0.3f, 0, -1);
    glVertex4f(0.8f, 0.3f, 0, -1);
    glVertex4f(0.5f, 0.8f, 0, -1);
    glEnd();
    /* Right half: a vertex at w = 0 (a point at infinity). */
    glViewport(64, 0, 64, 128);
    glBegin(GL_TRIANGLES);
    glColor3f(1, 1, 0);
    glVertex4f(-0.8f, -0.8f, 0, 1);
    glColor3f(0, 1, 1);
    glVertex4f(0.8f, -0.8f, 0, 1);
    glColor3f(1, 0, 1);
    glVertex4f(0.0f, 1.0f, 0, 0);
    glEnd();
    /* A line from in front to behind the eye. */
    glBegin(GL_LINES);
    glColor3f(1, 1, 1);
    glVertex4f(-0.9f, 0.9f, 0, 1);
    glColor3f(1, 0.5f, 0);
    glVertex4f(0.5f, -0.5f, 0, -0.5f);
    glEnd();
    return end_test();
}
