/* A submission in two files: main.c and draw.c. */
#include <GL/glut.h>
#include "draw.h"
int main(int argc, char **argv) {
    glutInit(&argc, argv);
    glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGB);
    glutInitWindowSize(64, 64);
    glutCreateWindow("hw1");
    glutDisplayFunc(draw);
    glutKeyboardFunc(key);
    glutMainLoop();
    return 0;
}
