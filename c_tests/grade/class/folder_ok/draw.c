#include <GL/glut.h>
#include "draw.h"
static float g;
void draw(void) {
    glClearColor(0, 0, 0.3, 1);
    glClear(GL_COLOR_BUFFER_BIT);
    glColor3f(1 - g, g, 0);
    glBegin(GL_TRIANGLES);
    glVertex2f(-0.8, -0.8); glVertex2f(0.8, -0.8); glVertex2f(0, 0.8);
    glEnd();
    glutSwapBuffers();
}
void key(unsigned char k, int x, int y) { if (k == 'g') { g = 1; glutPostRedisplay(); } }
