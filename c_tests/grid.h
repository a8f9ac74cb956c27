/*
 * grid.h - a grid of tens of thousands of flat triangles over a 384x256
 * buffer, for the programs that read the framebuffer while softgl may still
 * be shading earlier triangles on another thread (a scene of 8,192
 * triangles is handed to a worker as soon as it is full).
 *
 * Cells of 3x2 pixels, each split along its diagonal into two triangles of
 * their own flat colour: vertices on integer positions and no pixel centre
 * on an edge, so every implementation covers the same pixels. 128x128
 * cells: 32,768 triangles, four full scenes.
 */
#ifndef SOFTGL_C_TESTS_GRID_H
#define SOFTGL_C_TESTS_GRID_H

#define GRID_W 384
#define GRID_H 256
#define GRID_COLS 128
#define GRID_ROWS 128

static GLubyte grid_pixels[GRID_W * GRID_H * 4];

/* Window coordinates are pixels. */
static void grid_projection(void)
{
    glViewport(0, 0, GRID_W, GRID_H);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(0, GRID_W, 0, GRID_H, -1, 1);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glShadeModel(GL_FLAT);
}

/* Rows row0 .. row1 - 1 of cells, their colours varied by `seed`. */
static void draw_grid_rows(int seed, int row0, int row1)
{
    int cx, cy;
    glBegin(GL_TRIANGLES);
    for (cy = row0; cy < row1; cy++) {
        for (cx = 0; cx < GRID_COLS; cx++) {
            int x0 = cx * 3, y0 = cy * 2, x1 = x0 + 3, y1 = y0 + 2;
            glColor4ub((GLubyte)(cx * 2 + seed * 37), (GLubyte)(cy * 2 + seed * 11), 0x40, 255);
            glVertex2i(x0, y0);
            glVertex2i(x1, y0);
            glVertex2i(x1, y1);
            glColor4ub((GLubyte)(cx * 2 + seed * 37), (GLubyte)(cy * 2 + seed * 11), 0xc0, 255);
            glVertex2i(x0, y0);
            glVertex2i(x1, y1);
            glVertex2i(x0, y1);
        }
    }
    glEnd();
}

static void draw_grid(int seed)
{
    draw_grid_rows(seed, 0, GRID_ROWS);
}

/* FNV-1a of n bytes. */
static unsigned grid_hash(const GLubyte *p, size_t n)
{
    unsigned h = 2166136261u;
    size_t i;
    for (i = 0; i < n; i++)
        h = (h ^ p[i]) * 16777619u;
    return h;
}

/* The pixels (of w x h RGBA bytes) whose alpha is not 0: drawn ones. */
static int grid_drawn(const GLubyte *p, int w, int h)
{
    int i, n = 0;
    for (i = 0; i < w * h; i++)
        n += p[i * 4 + 3] != 0;
    return n;
}

/* Reads the whole buffer into grid_pixels. */
static void grid_read(void)
{
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    glReadPixels(0, 0, GRID_W, GRID_H, GL_RGBA, GL_UNSIGNED_BYTE, grid_pixels);
}

/* Prints `what`, the drawn pixels and the hash of w x h RGBA bytes. */
static void show_image(const char *what, const GLubyte *p, int w, int h)
{
    printf("%s %d %08x\n", what, grid_drawn(p, w, h), grid_hash(p, (size_t)w * h * 4));
}

#endif
