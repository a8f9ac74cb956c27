/* Destination alpha of a GLUT window: without GLUT_ALPHA there is none, so
 * it reads as 1 and writes of alpha are dropped; with "alpha" as argument
 * the window asks for GLUT_ALPHA and keeps the alpha it is given.
 *
 * Left half: an orange quad blended GL_DST_ALPHA, GL_ONE_MINUS_DST_ALPHA
 * over a clear of alpha 0 (orange without alpha, grey with it).
 * Top right: a blue quad of alpha 0.25, then yellow blended the same way
 * (yellow without alpha, a blue-yellow mix with it).
 * Bottom right: what glReadPixels and GL_ALPHA_BITS report, as a colour
 * (red = the alpha read back, green = GL_ALPHA_BITS / 8). */
#include <GL/glut.h>
#include <stdio.h>
#include <string.h>

static void quad(float x0, float y0, float x1, float y1)
{
    glBegin(GL_QUADS);
    glVertex2f(x0, y0);
    glVertex2f(x1, y0);
    glVertex2f(x1, y1);
    glVertex2f(x0, y1);
    glEnd();
}

static void display(void)
{
    GLubyte px[4];
    GLint bits = -1;

    glClearColor(0.2f, 0.2f, 0.2f, 0.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    glGetIntegerv(GL_ALPHA_BITS, &bits);
    glReadPixels(48, 16, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, px);

    glBlendFunc(GL_DST_ALPHA, GL_ONE_MINUS_DST_ALPHA);
    glEnable(GL_BLEND);
    glColor4f(1.0f, 0.5f, 0.0f, 1.0f);
    quad(-1, -1, 0, 1);

    glDisable(GL_BLEND);
    glColor4f(0.0f, 0.0f, 1.0f, 0.25f);
    quad(0, 0, 1, 1);
    glEnable(GL_BLEND);
    glColor4f(1.0f, 1.0f, 0.0f, 1.0f);
    quad(0, 0, 1, 1);
    glDisable(GL_BLEND);

    glColor4f(px[3] / 255.0f, bits / 8.0f, 0.5f, 1.0f);
    quad(0, -1, 1, 0);

    printf("alpha_bits=%d cleared_alpha=%d\n", bits, px[3]);
    fflush(stdout);
    glFlush();
}

int main(int argc, char **argv)
{
    int alpha = argc > 1 && strcmp(argv[1], "alpha") == 0;
    glutInit(&argc, argv);
    glutInitDisplayMode(GLUT_SINGLE | GLUT_RGB | (alpha ? GLUT_ALPHA : 0));
    glutInitWindowSize(64, 64);
    glutCreateWindow("dst_alpha");
    glutDisplayFunc(display);
    glutMainLoop();
    return 0;
}
