/* Wrong: ignores the key, so the triangle stays red. */
#include <GL/glut.h>
void draw(void) {
    glClearColor(0, 0, 0.3, 1);
    glClear(GL_COLOR_BUFFER_BIT);
    glColor3f(1, 0, 0);
    glBegin(GL_TRIANGLES);
    glVertex2f(-0.8, -0.8); glVertex2f(0.8, -0.8); glVertex2f(0, 0.8);
    glEnd();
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
