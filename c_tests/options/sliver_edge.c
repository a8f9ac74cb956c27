/*
 * sliver_edge.c - an edge 1/1024 pixel right of a column of pixel centres,
 * for the exact quality mode (tests/options.rs).
 *
 * One unit is one pixel (64x64). The triangle (2, 2), (10.5 + 1/1024, 2),
 * (10.5 + 1/1024, 60) has its vertical right edge just right of the centres
 * x = 10.5 of column 10, which are therefore inside for rows 2..59 (58
 * pixels; the hypotenuse x = 2 + (y - 2) * 8.500977 / 58 passes 10.5 at
 * y = 59.993). Column 9 is inside up to y = 53.17: rows 2..52, 51 pixels,
 * in either mode. Snapped to 1/256 pixel the edge lands on the centres, and a right
 * edge through a centre leaves it out: the conformant mode draws none of
 * them. Prints the number of lit pixels of columns 9 and 10.
 */
#include "../common.h"

int main(void)
{
    static GLubyte pixels[64 * 64 * 4];
    const GLfloat edge = 10.5f + 1.0f / 1024.0f;
    int y, col9 = 0, col10 = 0;

    begin_state_test();
    OSMesaMakeCurrent(test_ctx, test_buffer = realloc(test_buffer, 64 * 64 * 4), GL_UNSIGNED_BYTE, 64, 64);
    glViewport(0, 0, 64, 64);
    pixel_projection(64, 64);
    glClear(GL_COLOR_BUFFER_BIT);
    glBegin(GL_TRIANGLES);
    glVertex2f(2, 2);
    glVertex2f(edge, 2);
    glVertex2f(edge, 60);
    glEnd();
    glReadPixels(0, 0, 64, 64, GL_RGBA, GL_UNSIGNED_BYTE, pixels);
    for (y = 0; y < 64; y++) {
        col9 += pixels[(y * 64 + 9) * 4] != 0;
        col10 += pixels[(y * 64 + 10) * 4] != 0;
    }
    printf("column9 %d\ncolumn10 %d\n", col9, col10);
    return glGetError() == GL_NO_ERROR ? 0 : 3;
}
