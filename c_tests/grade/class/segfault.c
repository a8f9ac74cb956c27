/* Crashes in its display callback. */
#include <GL/glut.h>
#include <stddef.h>
void draw(void) {
    int *p = NULL;
    glClear(GL_COLOR_BUFFER_BIT);
    *p = 1;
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
