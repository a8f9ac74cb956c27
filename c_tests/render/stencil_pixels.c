/* The stencil buffer written through pixel rectangles, shown by drawing
 * under the stencil test: a 32x32 stencil image of rings (values 0..3)
 * drawn with glDrawPixels(GL_STENCIL_INDEX) from unsigned bytes (bottom
 * left), from GL_FLOAT (bottom right, under a stencil write mask of 0x2),
 * copied with glCopyPixels(GL_STENCIL) zoomed by 2 and by (-1, 1) (top),
 * and finally, with the scissor on, read back with glReadPixels and drawn
 * again one cell to the right. Each stencil value then selects a colour
 * with GL_EQUAL. */
#include "../common.h"

#define N 32

static GLubyte rings[N][N];
static GLfloat rings_f[N][N];
static GLubyte back[N][N];

static void show(GLint value, float r, float g, float b)
{
    glStencilFunc(GL_EQUAL, value, 0xff);
    glColor3f(r, g, b);
    glRecti(0, 0, 128, 128);
}

int main(int argc, char **argv)
{
    int x, y;
    begin_stencil_test(argc, argv, 128, 128);
    for (y = 0; y < N; y++)
        for (x = 0; x < N; x++) {
            int dx = x - N / 2, dy = y - N / 2;
            rings[y][x] = (GLubyte)(((dx * dx + dy * dy) / 40) % 4);
            rings_f[y][x] = (GLfloat)rings[y][x] + 0.25f;
        }
    glClearColor(0, 0, 0, 1);
    glClearStencil(0);
    glClear(GL_COLOR_BUFFER_BIT | GL_STENCIL_BUFFER_BIT);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(0, 128, 0, 128, -1, 1);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    glPixelStorei(GL_PACK_ALIGNMENT, 1);

    glRasterPos2i(2, 2);
    glDrawPixels(N, N, GL_STENCIL_INDEX, GL_UNSIGNED_BYTE, rings);
    glStencilMask(0x2);
    glRasterPos2i(40, 2);
    glDrawPixels(N, N, GL_STENCIL_INDEX, GL_FLOAT, rings_f);
    glStencilMask(0xff);
    glPixelZoom(2.0f, 2.0f);
    glRasterPos2i(2, 50);
    glCopyPixels(2, 2, N, N, GL_STENCIL);
    glPixelZoom(-1.0f, 1.0f);
    glRasterPos2i(126, 50);
    glCopyPixels(2, 2, N, N, GL_STENCIL);
    glPixelZoom(1.0f, 1.0f);
    glEnable(GL_SCISSOR_TEST);
    glScissor(0, 0, 128, 40);
    glReadPixels(2, 2, N, N, GL_STENCIL_INDEX, GL_UNSIGNED_BYTE, back);
    glRasterPos2i(80, 10);
    glDrawPixels(N, N, GL_STENCIL_INDEX, GL_UNSIGNED_BYTE, back);
    glDisable(GL_SCISSOR_TEST);

    glEnable(GL_STENCIL_TEST);
    glStencilOp(GL_KEEP, GL_KEEP, GL_KEEP);
    show(0, 0.1f, 0.1f, 0.3f);
    show(1, 1.0f, 0.3f, 0.2f);
    show(2, 0.2f, 0.9f, 0.3f);
    show(3, 1.0f, 1.0f, 0.4f);
    glDisable(GL_STENCIL_TEST);
    return end_test();
}
