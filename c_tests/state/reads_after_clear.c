/* Reads right after a glClear of a large buffer, made before anything is
 * drawn (softgl records such a clear for the bands of the binned scene to
 * do, so every read or write of the framebuffer must do it first), and
 * clears in a row, each after the one before: glReadPixels of colour and
 * depth, the OSMesa buffer after glFinish and glFlush, glCopyPixels,
 * glDrawPixels, glBitmap, glCopyTexImage2D, points, clears in a row
 * (scissored, masked, more than are recorded), a frame loop and a context
 * switch right after a clear. Each line: drawn pixels (alpha not 0) and a
 * hash, or depths. */
#include "../common.h"
#include "../grid.h"

static GLubyte tex_pixels[256 * 256 * 4];
static GLfloat depths[GRID_W * GRID_H];

/* Depths at a few places, then the number of distinct ones. */
static void show_depths(const char *what)
{
    static const int at[][2] = {{0, 0}, {GRID_W - 1, GRID_H - 1}, {100, 37}, {300, 200}};
    int i, distinct = 1;
    glReadPixels(0, 0, GRID_W, GRID_H, GL_DEPTH_COMPONENT, GL_FLOAT, depths);
    printf("%s", what);
    for (i = 0; i < 4; i++)
        print_float(depths[at[i][1] * GRID_W + at[i][0]]);
    for (i = 1; i < GRID_W * GRID_H; i++)
        distinct += depths[i] != depths[i - 1];
    printf(" runs %d\n", distinct);
}

static void clear_to(float r, float g, float b, float a, double depth)
{
    glClearColor(r, g, b, a);
    glClearDepth(depth);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
}

int main(void)
{
    static const GLubyte bitmap[8] = {0xff, 0x81, 0x81, 0x81, 0x81, 0x81, 0x81, 0xff};
    GLubyte block[16 * 16 * 4];
    OSMesaContext first;
    GLubyte *first_buffer;
    int i;

    make_test_context(GRID_W, GRID_H, 16);
    grid_projection();
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);

    clear_to(0.2f, 0.4f, 0.6f, 0.8f, 0.25);
    grid_read();
    show_image("read_pixels", grid_pixels, GRID_W, GRID_H);
    clear_to(0.1f, 0.3f, 0.5f, 0.7f, 0.75);
    show_depths("read_depth");

    clear_to(0.9f, 0.1f, 0.2f, 1.0f, 1.0);
    glFinish();
    show_image("osmesa_finish", test_buffer, GRID_W, GRID_H);
    clear_to(0.3f, 0.9f, 0.1f, 1.0f, 1.0);
    glFlush();
    show_image("osmesa_flush", test_buffer, GRID_W, GRID_H);

    /* Colour, then depth in a scissor box, then colour with a mask: each
     * after the one before. */
    glClearColor(1.0f, 0.5f, 0.25f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    glEnable(GL_SCISSOR_TEST);
    glScissor(50, 20, 200, 100);
    glClearDepth(0.5);
    glClear(GL_DEPTH_BUFFER_BIT);
    glScissor(120, 60, 200, 150);
    glColorMask(GL_FALSE, GL_TRUE, GL_FALSE, GL_TRUE);
    glClearColor(0.0f, 0.0f, 1.0f, 0.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
    glDisable(GL_SCISSOR_TEST);
    grid_read();
    show_image("clears_in_a_row", grid_pixels, GRID_W, GRID_H);
    show_depths("clears_in_a_row.depth");

    /* More clears than are kept for later, then a grid over them. */
    for (i = 0; i < 7; i++)
        clear_to(i / 7.0f, 0.5f, 1.0f - i / 7.0f, 1.0f, i / 7.0);
    grid_read();
    show_image("seven_clears", grid_pixels, GRID_W, GRID_H);
    glEnable(GL_DEPTH_TEST);
    for (i = 0; i < 3; i++)
        clear_to(0.0f, 0.0f, 0.0f, 0.0f, 1.0);
    draw_grid(1);
    glDisable(GL_DEPTH_TEST);
    grid_read();
    show_image("clears_then_grid", grid_pixels, GRID_W, GRID_H);

    clear_to(0.5f, 0.25f, 0.125f, 1.0f, 1.0);
    glRasterPos2i(0, GRID_H / 2);
    glCopyPixels(0, 0, GRID_W, GRID_H / 2, GL_COLOR);
    grid_read();
    show_image("copy_pixels", grid_pixels, GRID_W, GRID_H);

    for (i = 0; i < 16 * 16 * 4; i++)
        block[i] = (GLubyte)(i * 7);
    clear_to(0.25f, 0.5f, 0.75f, 1.0f, 1.0);
    glRasterPos2i(30, 40);
    glDrawPixels(16, 16, GL_RGBA, GL_UNSIGNED_BYTE, block);
    grid_read();
    show_image("draw_pixels", grid_pixels, GRID_W, GRID_H);

    clear_to(0.0f, 0.0f, 0.0f, 0.0f, 1.0);
    glColor3f(1.0f, 1.0f, 0.0f);
    glRasterPos2i(200, 100);
    glBitmap(8, 8, 0, 0, 0, 0, bitmap);
    grid_read();
    show_image("bitmap", grid_pixels, GRID_W, GRID_H);

    clear_to(0.0f, 0.0f, 0.0f, 0.0f, 1.0);
    glColor3f(1.0f, 0.0f, 1.0f);
    glBegin(GL_POINTS);
    glVertex2f(20.5f, 200.5f);
    glVertex2f(370.5f, 3.5f);
    glEnd();
    grid_read();
    show_image("points", grid_pixels, GRID_W, GRID_H);

    clear_to(0.0f, 0.5f, 1.0f, 1.0f, 1.0);
    glCopyTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 0, 0, 256, 256, 0);
    glGetTexImage(GL_TEXTURE_2D, 0, GL_RGBA, GL_UNSIGNED_BYTE, tex_pixels);
    show_image("copy_tex_image", tex_pixels, 256, 256);

    /* A frame loop: clear, a few triangles, glFinish. */
    for (i = 0; i < 3; i++) {
        char name[32];
        clear_to(0.1f * i, 0.2f, 0.3f, 1.0f, 1.0);
        draw_grid_rows(i, 10 * i, 10 * i + 5);
        glFinish();
        sprintf(name, "frame%d", i);
        show_image(name, test_buffer, GRID_W, GRID_H);
    }

    /* Another context made current right after a clear: the first one's
     * buffer gets the clear. */
    first = test_ctx;
    first_buffer = test_buffer;
    clear_to(0.125f, 0.25f, 1.0f, 1.0f, 1.0);
    make_test_context(GRID_W, GRID_H, 0);
    show_image("switched.first_buffer", first_buffer, GRID_W, GRID_H);
    OSMesaDestroyContext(first);
    free(first_buffer);
    show_error("error");
    return end_state_test();
}
