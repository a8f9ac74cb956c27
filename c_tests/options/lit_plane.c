/*
 * lit_plane.c - a plane lit by a nearby point light, for the per-pixel
 * shading option (tests/options.rs works out the expected colours).
 *
 * A 64x64 buffer, glOrtho(-1, 1, -1, 1, -2, 2): pixel (px, py) has its
 * centre at eye x = (px + 0.5) / 32 - 1, y likewise. One quad fills the
 * buffer in the plane z = 0 with normal (0, 0, 1); light 0 is positional at
 * (0, 0, 1), infinite viewer, no ambient. argv[1] picks the material:
 *   diffuse   diffuse (1, 1, 1): red = 255 * n.L = 255 / sqrt(x^2 + y^2 + 1)
 *   specular  specular (1, 1, 1), shininess 10, no diffuse
 * Prints the red channel of every pixel, one line per row, bottom row first.
 */
#include "../common.h"

int main(int argc, char **argv)
{
    static const GLfloat black[] = {0, 0, 0, 1}, white[] = {1, 1, 1, 1};
    static const GLfloat pos[] = {0, 0, 1, 1};
    static GLubyte pixels[64 * 64 * 4];
    int specular = argc > 1 && strcmp(argv[1], "specular") == 0;
    int x, y;

    begin_state_test();
    OSMesaMakeCurrent(test_ctx, test_buffer = realloc(test_buffer, 64 * 64 * 4), GL_UNSIGNED_BYTE, 64, 64);
    glViewport(0, 0, 64, 64);
    glMatrixMode(GL_PROJECTION);
    glOrtho(-1, 1, -1, 1, -2, 2);
    glMatrixMode(GL_MODELVIEW);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glLightModelfv(GL_LIGHT_MODEL_AMBIENT, black);
    glLightfv(GL_LIGHT0, GL_POSITION, pos);
    glMaterialfv(GL_FRONT, GL_AMBIENT, black);
    glMaterialfv(GL_FRONT, GL_DIFFUSE, specular ? black : white);
    glMaterialfv(GL_FRONT, GL_SPECULAR, specular ? white : black);
    glMaterialf(GL_FRONT, GL_SHININESS, 10);
    glClear(GL_COLOR_BUFFER_BIT);
    glNormal3f(0, 0, 1);
    glBegin(GL_QUADS);
    glVertex2f(-1, -1);
    glVertex2f(1, -1);
    glVertex2f(1, 1);
    glVertex2f(-1, 1);
    glEnd();
    glReadPixels(0, 0, 64, 64, GL_RGBA, GL_UNSIGNED_BYTE, pixels);
    for (y = 0; y < 64; y++) {
        for (x = 0; x < 64; x++)
            printf("%s%d", x ? " " : "", pixels[(y * 64 + x) * 4]);
        printf("\n");
    }
    return glGetError() == GL_NO_ERROR ? 0 : 3;
}
