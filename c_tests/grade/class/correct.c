/* Right: written differently from the solution, same picture. */
#include <GL/glut.h>
int state = 0;
void draw() {
    glClearColor(0, 0, 0.3, 1);
    glClear(GL_COLOR_BUFFER_BIT);
    glColor3f(state ? 0 : 1, state ? 1 : 0, 0);
    glBegin(GL_POLYGON);
    glVertex2f(-0.8, -0.8); glVertex2f(0.8, -0.8); glVertex2f(0, 0.8);
    glEnd();
    glutSwapBuffers();
}
void key(unsigned char k, int x, int y) { if (k == 'g') { state = 1; glutPostRedisplay(); } }
void main(int argc, char **argv) {
    glutInit(&argc, argv);
    glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGB);
    glutInitWindowSize(64, 64);
    glutCreateWindow("hw1");
    glutDisplayFunc(draw);
    glutKeyboardFunc(key);
    glutMainLoop();
}
