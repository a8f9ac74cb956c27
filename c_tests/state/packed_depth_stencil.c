/* GL_EXT_packed_depth_stencil: GL_DEPTH_STENCIL with
 * GL_UNSIGNED_INT_24_8 through glReadPixels (plain, byte-swapped, with
 * index shift/offset and depth scale/bias), glDrawPixels (under the
 * stencil write mask and the depth mask, with the depth test and colour
 * untouched), glCopyPixels, and as a texture format (glTexImage2D,
 * glTexSubImage2D, glGetTexImage as depth-stencil and as depth,
 * glCopyTexImage2D, glGetTexLevelParameter sizes); and the errors of
 * mismatched formats and types. */
#include "../common.h"

#ifndef GL_DEPTH_STENCIL_EXT
#define GL_DEPTH_STENCIL_EXT 0x84F9
#endif
#ifndef GL_UNSIGNED_INT_24_8_EXT
#define GL_UNSIGNED_INT_24_8_EXT 0x84FA
#endif
#ifndef GL_DEPTH24_STENCIL8_EXT
#define GL_DEPTH24_STENCIL8_EXT 0x88F0
#endif
#ifndef GL_TEXTURE_STENCIL_SIZE_EXT
#define GL_TEXTURE_STENCIL_SIZE_EXT 0x88F1
#endif
#ifndef GL_TEXTURE_DEPTH_SIZE
#define GL_TEXTURE_DEPTH_SIZE 0x884A
#endif
#ifndef GL_DEPTH_COMPONENT24
#define GL_DEPTH_COMPONENT24 0x81A6
#endif

#define DS GL_DEPTH_STENCIL_EXT
#define U248 GL_UNSIGNED_INT_24_8_EXT

static void print_words(const char *name, const GLuint *v, int n)
{
    int i;
    printf("%s", name);
    for (i = 0; i < n; i++)
        printf(" %08x", v[i]);
    printf("\n");
}

/* Row y (8 pixels) as packed depth-stencil words. */
static void read_ds(const char *name, int y)
{
    GLuint v[8];
    memset(v, 0xee, sizeof v);
    glReadPixels(0, y, 8, 1, DS, U248, v);
    print_words(name, v, 8);
    show_error(name);
}

/* Row y's colour (red of 8 pixels), depth (as floats) and stencil. */
static void read_parts(const char *name, int y)
{
    GLubyte c[32], s[8];
    GLfloat d[8];
    int i;
    glReadPixels(0, y, 8, 1, GL_RGBA, GL_UNSIGNED_BYTE, c);
    glReadPixels(0, y, 8, 1, GL_DEPTH_COMPONENT, GL_FLOAT, d);
    glReadPixels(0, y, 8, 1, GL_STENCIL_INDEX, GL_UNSIGNED_BYTE, s);
    printf("%s.red", name);
    for (i = 0; i < 8; i++)
        printf(" %u", c[4 * i]);
    printf("\n%s.depth", name);
    for (i = 0; i < 8; i++)
        print_approx(d[i]);
    printf("\n%s.stencil", name);
    for (i = 0; i < 8; i++)
        printf(" %u", s[i]);
    printf("\n");
    show_error(name);
}

static void level_params(const char *name)
{
    static const GLenum pnames[] = {GL_TEXTURE_INTERNAL_FORMAT, GL_TEXTURE_WIDTH, GL_TEXTURE_DEPTH_SIZE,
                                    GL_TEXTURE_STENCIL_SIZE_EXT, GL_TEXTURE_RED_SIZE, GL_TEXTURE_LUMINANCE_SIZE};
    static const char *names[] = {"internal_format", "width", "depth_size", "stencil_size", "red_size",
                                  "luminance_size"};
    int i;
    for (i = 0; i < 6; i++) {
        GLint v = -1;
        glGetTexLevelParameteriv(GL_TEXTURE_2D, 0, pnames[i], &v);
        printf("%s.%s %d\n", name, names[i], v);
        show_error(name);
    }
}

int main(void)
{
    /* Depths llvmpipe's float round trip keeps exactly (it writes 0xc00000
     * as 0xc00001). */
    static const GLuint words[8] = {0x00000000u, 0x000000ffu, 0x12345601u, 0x80000080u,
                                    0xffffff00u, 0x40000011u, 0xaaaaaafeu, 0x5555557fu};
    GLuint buf[16], swapped[8];
    GLubyte ub[16];
    GLfloat f[16];
    int i;
    test_stencil_bits = 8;
    make_test_context(16, 16, 0);
    pixel_projection(16, 16);
    show_error("start");

    /* Clear values read back packed. */
    glClearDepth(0.5);
    glClearStencil(0x5a);
    glClear(GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT | GL_COLOR_BUFFER_BIT);
    read_ds("read.clear", 0);
    glPixelStorei(GL_PACK_SWAP_BYTES, GL_TRUE);
    read_ds("read.clear.swapped", 0);
    glPixelStorei(GL_PACK_SWAP_BYTES, GL_FALSE);

    /* glDrawPixels: depth and stencil written, colour and tests aside. */
    glColor3f(1, 1, 1);
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_NEVER);
    glRasterPos2i(0, 1);
    glDrawPixels(8, 1, DS, U248, words);
    show_error("draw");
    read_ds("draw", 1);
    read_parts("draw", 1);
    glDepthFunc(GL_LESS);
    glDisable(GL_DEPTH_TEST);
    /* Under a stencil write mask and with the depth mask off. */
    glStencilMask(0x0f);
    glDepthMask(GL_FALSE);
    glRasterPos2i(0, 2);
    glDrawPixels(8, 1, DS, U248, words);
    read_ds("draw.masked", 2);
    glStencilMask(0xff);
    glDepthMask(GL_TRUE);
    /* Byte-swapped, zoomed 2x horizontally. */
    for (i = 0; i < 8; i++)
        swapped[i] = (words[i] >> 24) | ((words[i] >> 8) & 0xff00u) | ((words[i] << 8) & 0xff0000u) | (words[i] << 24);
    glPixelStorei(GL_UNPACK_SWAP_BYTES, GL_TRUE);
    glPixelZoom(2.0f, 1.0f);
    glRasterPos2i(0, 3);
    glDrawPixels(4, 1, DS, U248, swapped);
    glPixelZoom(1.0f, 1.0f);
    glPixelStorei(GL_UNPACK_SWAP_BYTES, GL_FALSE);
    read_ds("draw.swapped.zoom2", 3);
    /* Pixel transfer: index shift/offset on stencil, scale/bias on depth. */
    glPixelTransferi(GL_INDEX_OFFSET, 3);
    glPixelTransferf(GL_DEPTH_SCALE, 0.5f);
    glPixelTransferf(GL_DEPTH_BIAS, 0.25f);
    glRasterPos2i(0, 4);
    glDrawPixels(8, 1, DS, U248, words);
    read_ds("read.transfer", 1);
    glPixelTransferi(GL_INDEX_OFFSET, 0);
    glPixelTransferf(GL_DEPTH_SCALE, 1.0f);
    glPixelTransferf(GL_DEPTH_BIAS, 0.0f);
    read_parts("draw.transfer", 4);

    /* glCopyPixels of both, onto row 5. */
    glRasterPos2i(0, 5);
    glCopyPixels(0, 1, 8, 1, DS);
    show_error("copy");
    read_ds("copy", 5);

    /* Rows through the pack layout: 3 pixels a row, alignment 8 pads each
     * to 16 bytes. */
    glPixelStorei(GL_PACK_ALIGNMENT, 8);
    memset(buf, 0xee, sizeof buf);
    glReadPixels(0, 1, 3, 2, DS, U248, buf);
    print_words("read.aligned", buf, 8);
    glPixelStorei(GL_PACK_ALIGNMENT, 4);

    /* Errors. */
    glReadPixels(0, 0, 1, 1, DS, GL_UNSIGNED_INT, buf);
    show_error("read.ds.uint");
    glReadPixels(0, 0, 1, 1, DS, GL_FLOAT, buf);
    show_error("read.ds.float");
    glReadPixels(0, 0, 1, 1, DS, GL_UNSIGNED_BYTE, buf);
    show_error("read.ds.ubyte");
    glReadPixels(0, 0, 1, 1, DS, GL_BITMAP, buf);
    show_error("read.ds.bitmap");
    glReadPixels(0, 0, 1, 1, GL_DEPTH_COMPONENT, U248, buf);
    show_error("read.depth.24_8");
    glReadPixels(0, 0, 1, 1, GL_STENCIL_INDEX, U248, buf);
    show_error("read.stencil.24_8");
    glReadPixels(0, 0, 1, 1, GL_RGBA, U248, buf);
    show_error("read.rgba.24_8");
    glReadPixels(0, 0, 1, 1, GL_LUMINANCE_ALPHA, U248, buf);
    show_error("read.la.24_8");
    glDrawPixels(1, 1, DS, GL_UNSIGNED_SHORT, buf);
    show_error("draw.ds.ushort");
    glDrawPixels(1, 1, GL_RGBA, U248, buf);
    show_error("draw.rgba.24_8");
    glDrawPixels(1, 1, GL_DEPTH_COMPONENT, U248, buf);
    show_error("draw.depth.24_8");
    glCopyPixels(0, 0, -1, 1, DS);
    show_error("copy.negative");

    /* Textures. */
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_DEPTH24_STENCIL8_EXT, 8, 1, 0, DS, U248, words);
    show_error("tex.d24s8");
    level_params("tex.d24s8");
    memset(buf, 0xee, sizeof buf);
    glGetTexImage(GL_TEXTURE_2D, 0, DS, U248, buf);
    print_words("tex.d24s8.get", buf, 8);
    show_error("tex.d24s8.get");
    glGetTexImage(GL_TEXTURE_2D, 0, GL_DEPTH_COMPONENT, GL_FLOAT, f);
    printf("tex.d24s8.get.depth");
    for (i = 0; i < 8; i++)
        print_approx(f[i]);
    printf("\n");
    show_error("tex.d24s8.get.depth");
    glGetTexImage(GL_TEXTURE_2D, 0, GL_RGBA, GL_UNSIGNED_BYTE, ub);
    show_error("tex.d24s8.get.rgba");
    glTexSubImage2D(GL_TEXTURE_2D, 0, 2, 0, 3, 1, DS, U248, words + 5);
    show_error("tex.d24s8.sub");
    glGetTexImage(GL_TEXTURE_2D, 0, DS, U248, buf);
    print_words("tex.d24s8.sub.get", buf, 8);
    /* Depth alone into a depth-stencil image (its stencil there is
     * undefined: Mesa's drivers leave different values). */
    glTexSubImage2D(GL_TEXTURE_2D, 0, 0, 0, 2, 1, GL_DEPTH_COMPONENT, GL_FLOAT, f + 4);
    show_error("tex.d24s8.sub.depth");
    glGetTexImage(GL_TEXTURE_2D, 0, DS, U248, buf);
    for (i = 0; i < 8; i++)
        buf[i] >>= 8;
    print_words("tex.d24s8.sub.depth.get.depth", buf, 8);
    glTexSubImage2D(GL_TEXTURE_2D, 0, 0, 0, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, ub);
    show_error("tex.d24s8.sub.rgba");
    glTexImage2D(GL_TEXTURE_2D, 0, DS, 8, 1, 0, DS, U248, words);
    show_error("tex.ds");
    level_params("tex.ds");
    glTexImage2D(GL_TEXTURE_2D, 0, GL_DEPTH24_STENCIL8_EXT, 1, 1, 0, GL_DEPTH_COMPONENT, GL_FLOAT, f);
    show_error("tex.d24s8.from_depth");
    glTexImage2D(GL_TEXTURE_2D, 0, GL_DEPTH_COMPONENT24, 8, 1, 0, DS, U248, words);
    show_error("tex.depth24.from_ds");
    glGetTexImage(GL_TEXTURE_2D, 0, GL_DEPTH_COMPONENT, GL_FLOAT, f);
    printf("tex.depth24.from_ds.get");
    for (i = 0; i < 8; i++)
        print_approx(f[i]);
    printf("\n");
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 1, 1, 0, DS, U248, words);
    show_error("tex.rgba.from_ds");
    glTexImage2D(GL_TEXTURE_2D, 0, GL_DEPTH24_STENCIL8_EXT, 1, 1, 0, DS, GL_UNSIGNED_INT, words);
    show_error("tex.d24s8.uint");
    glTexImage2D(GL_TEXTURE_2D, 0, GL_DEPTH24_STENCIL8_EXT, 1, 1, 0, GL_RGBA, U248, words);
    show_error("tex.d24s8.rgba_24_8");
    /* A depth texture read back as depth-stencil. */
    glGetTexImage(GL_TEXTURE_2D, 0, DS, U248, buf);
    show_error("tex.depth24.get.ds");
    /* glCopyTexImage2D of depth and stencil (rows 1 and 2). */
    glCopyTexImage2D(GL_TEXTURE_2D, 0, GL_DEPTH24_STENCIL8_EXT, 0, 1, 8, 2, 0);
    show_error("tex.copy");
    level_params("tex.copy");
    memset(buf, 0xee, sizeof buf);
    glGetTexImage(GL_TEXTURE_2D, 0, DS, U248, buf);
    print_words("tex.copy.get", buf, 16);
    glCopyTexSubImage2D(GL_TEXTURE_2D, 0, 4, 0, 0, 5, 4, 1);
    show_error("tex.copy.sub");
    glGetTexImage(GL_TEXTURE_2D, 0, DS, U248, buf);
    print_words("tex.copy.sub.get", buf, 8);
    return end_state_test();
}
