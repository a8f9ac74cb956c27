/* Sets everything up but returns before glutMainLoop. */
#include <GL/glut.h>
void draw(void) { glClear(GL_COLOR_BUFFER_BIT); glutSwapBuffers(); }
int main(int argc, char **argv) {
    glutInit(&argc, argv);
    glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGB);
    glutInitWindowSize(64, 64);
    glutCreateWindow("hw1");
    glutDisplayFunc(draw);
    return 0;
}
