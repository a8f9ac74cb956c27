/* GL_EXT_packed_depth_stencil: glDrawPixels of GL_DEPTH_STENCIL /
 * GL_UNSIGNED_INT_24_8 writes depth and stencil (not colour), zoomed, under
 * the stencil write mask and the depth mask, then stencil- and depth-tested
 * quads show what was written: a depth ramp left to right and stencil
 * rings, a second image with a write mask of 0x02 and the depth mask off,
 * and a copy of both (glCopyPixels GL_DEPTH_STENCIL). The images are laid
 * out with GL_UNPACK_ALIGNMENT 8 and a row length, and byte-swapped. */
#include "../common.h"

#ifndef GL_DEPTH_STENCIL_EXT
#define GL_DEPTH_STENCIL_EXT 0x84F9
#endif
#ifndef GL_UNSIGNED_INT_24_8_EXT
#define GL_UNSIGNED_INT_24_8_EXT 0x84FA
#endif

#define W 33
#define H 32
/* GL_UNPACK_ROW_LENGTH 35 at an alignment of 8: rows of 36 words. */
#define ROW 35
#define STRIDE 36

static GLuint image[STRIDE * H];

static GLuint swap32(GLuint v)
{
    return (v >> 24) | ((v >> 8) & 0xff00u) | ((v << 8) & 0xff0000u) | (v << 24);
}

/* A depth ramp (0 at the left, 1 at the right) over stencil rings 1, 2, 3. */
static void make_image(int swapped)
{
    int x, y;
    for (y = 0; y < H; y++) {
        for (x = 0; x < STRIDE; x++) {
            double dx = x - W / 2.0, dy = y - H / 2.0;
            GLuint ring = (GLuint)(sqrt(dx * dx + dy * dy) / 6.0) % 4;
            GLuint depth = (GLuint)((x > W - 1 ? W - 1 : x) * (double)0xffffff / (W - 1));
            GLuint v = (depth << 8) | ring;
            image[y * STRIDE + x] = swapped ? swap32(v) : v;
        }
    }
}

/* Quads over the whole window at NDC depth z, one per stencil value. */
static void show(float z)
{
    static const float colors[4][3] = {{0.2f, 0.2f, 0.2f}, {1, 0.3f, 0.2f}, {0.2f, 0.9f, 0.3f}, {0.3f, 0.4f, 1}};
    int s;
    glEnable(GL_STENCIL_TEST);
    glStencilOp(GL_KEEP, GL_KEEP, GL_KEEP);
    for (s = 0; s < 4; s++) {
        glStencilFunc(GL_EQUAL, s, 0xff);
        glColor3fv(colors[s]);
        glBegin(GL_QUADS);
        glVertex3f(-1, -1, z);
        glVertex3f(1, -1, z);
        glVertex3f(1, 1, z);
        glVertex3f(-1, 1, z);
        glEnd();
    }
    glDisable(GL_STENCIL_TEST);
}

int main(int argc, char **argv)
{
    begin_stencil_test(argc, argv, 128, 128);
    glClearColor(0, 0, 0, 1);
    glClearStencil(0);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_LESS);

    glPixelStorei(GL_UNPACK_ALIGNMENT, 8);
    glPixelStorei(GL_UNPACK_ROW_LENGTH, ROW);
    /* The left half: zoomed 2x, colour untouched (the colour buffer
     * keeps the clear colour until the quads). */
    make_image(0);
    glRasterPos2f(-1, -1);
    glPixelZoom(2, 2);
    glDrawPixels(W, H, GL_DEPTH_STENCIL_EXT, GL_UNSIGNED_INT_24_8_EXT, image);
    /* The top right: byte-swapped, stencil write mask 0x02, no depth write
     * (the depth stays cleared: every quad passes the depth test there). */
    make_image(1);
    glPixelStorei(GL_UNPACK_SWAP_BYTES, GL_TRUE);
    glStencilMask(0x02);
    glDepthMask(GL_FALSE);
    glRasterPos2f(0.1f, 0.1f);
    glPixelZoom(1.5f, 1.5f);
    glDrawPixels(W, H, GL_DEPTH_STENCIL_EXT, GL_UNSIGNED_INT_24_8_EXT, image);
    glPixelStorei(GL_UNPACK_SWAP_BYTES, GL_FALSE);
    glStencilMask(0xff);
    glDepthMask(GL_TRUE);
    glPixelStorei(GL_UNPACK_ROW_LENGTH, 0);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 4);
    /* The bottom right: a copy of part of the left image's depth and
     * stencil (depth test off for the copy: GL_ALWAYS). */
    glPixelZoom(1, 1);
    glDepthFunc(GL_ALWAYS);
    glRasterPos2f(0.1f, -0.9f);
    glCopyPixels(10, 10, 48, 40, GL_DEPTH_STENCIL_EXT);
    glDepthFunc(GL_LESS);
    /* Quads at NDC depth 0 (window depth 0.5): they pass where the image
     * put the depth beyond 0.5 (its right half), in its stencil's colour. */
    show(0.0f);
    return end_test();
}
