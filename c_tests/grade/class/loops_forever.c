/* Never returns from its display callback. */
#include <GL/glut.h>
volatile int spinning = 1;
void draw(void) {
    glClear(GL_COLOR_BUFFER_BIT);
    while (spinning)
        ;
    glutSwapBuffers();
}
int main(int argc, char **argv) {
    glutInit(&argc, argv);
    glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGB);
    glutInitWindowSize(64, 64);
    glutCreateWindow("hw1");
    glutDisplayFunc(draw);
    glutMainLoop();
    return 0;
}
