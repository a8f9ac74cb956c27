/* Does not compile: a missing semicolon. */
#include <GL/glut.h>
int main(int argc, char **argv) {
    glutInit(&argc, argv)
    return 0;
}
