/* Depth and stencil through pixel rectangles, read back in every type:
 * glDrawPixels(GL_STENCIL_INDEX) from each client type, under the stencil
 * write mask; glDrawPixels(GL_DEPTH_COMPONENT) from each type;
 * glCopyPixels(GL_STENCIL) and glCopyPixels(GL_DEPTH), zoomed and through
 * the depth test; glReadPixels of both in each type, plain and with index
 * shift/offset, GL_MAP_STENCIL and GL_DEPTH_SCALE/BIAS; and the error
 * rows. GL_BITMAP stencil
 * images are left out: Mesa 22.3 loops forever on glDrawPixels and
 * glReadPixels of GL_STENCIL_INDEX with GL_BITMAP ("Unsupported
 * format/type" without end). */
#include "../common.h"

static const GLenum types[] = {GL_UNSIGNED_BYTE, GL_BYTE, GL_UNSIGNED_SHORT, GL_SHORT,
                               GL_UNSIGNED_INT, GL_INT, GL_FLOAT};
static const char *type_names[] = {"ub", "b", "us", "s", "ui", "i", "f"};

/* Prints n values of the given type from buf. */
static void print_values(GLenum type, const void *buf, int n)
{
    int i;
    for (i = 0; i < n; i++) {
        switch (type) {
        case GL_UNSIGNED_BYTE: printf(" %u", ((const GLubyte *)buf)[i]); break;
        case GL_BYTE: printf(" %d", ((const GLbyte *)buf)[i]); break;
        case GL_UNSIGNED_SHORT: printf(" %u", ((const GLushort *)buf)[i]); break;
        case GL_SHORT: printf(" %d", ((const GLshort *)buf)[i]); break;
        case GL_UNSIGNED_INT: printf(" %u", ((const GLuint *)buf)[i]); break;
        case GL_INT: printf(" %d", ((const GLint *)buf)[i]); break;
        default: printf(" "); print_float(((const GLfloat *)buf)[i]); break;
        }
    }
}

/* Reads a row of 8 pixels of `format` at (0, y) in every type. */
static void read_all(const char *name, GLenum format, int y)
{
    GLuint buf[16];
    int t;
    for (t = 0; t < 7; t++) {
        memset(buf, 0xee, sizeof buf);
        glReadPixels(0, y, 8, 1, format, types[t], buf);
        printf("%s.%s", name, type_names[t]);
        print_values(types[t], buf, 8);
        printf("\n");
        show_error(name);
    }
}

static GLint shift, offset, map_stencil;
static GLfloat depth_scale, depth_bias;

/* Saves the transfer state and sets the identity (plain reads). */
static void transfer_off(void)
{
    glGetIntegerv(GL_INDEX_SHIFT, &shift);
    glGetIntegerv(GL_INDEX_OFFSET, &offset);
    glGetIntegerv(GL_MAP_STENCIL, &map_stencil);
    glGetFloatv(GL_DEPTH_SCALE, &depth_scale);
    glGetFloatv(GL_DEPTH_BIAS, &depth_bias);
    glPixelTransferi(GL_INDEX_SHIFT, 0);
    glPixelTransferi(GL_INDEX_OFFSET, 0);
    glPixelTransferi(GL_MAP_STENCIL, GL_FALSE);
    glPixelTransferf(GL_DEPTH_SCALE, 1.0f);
    glPixelTransferf(GL_DEPTH_BIAS, 0.0f);
}

static void transfer_on(void)
{
    glPixelTransferi(GL_INDEX_SHIFT, shift);
    glPixelTransferi(GL_INDEX_OFFSET, offset);
    glPixelTransferi(GL_MAP_STENCIL, map_stencil);
    glPixelTransferf(GL_DEPTH_SCALE, depth_scale);
    glPixelTransferf(GL_DEPTH_BIAS, depth_bias);
}

/* The stencil row y, as unsigned bytes, read without pixel transfer. */
static void read_stencil(const char *name, int y)
{
    GLubyte v[8];
    transfer_off();
    memset(v, 0xee, sizeof v);
    glReadPixels(0, y, 8, 1, GL_STENCIL_INDEX, GL_UNSIGNED_BYTE, v);
    printf("%s", name);
    print_values(GL_UNSIGNED_BYTE, v, 8);
    printf("\n");
    show_error(name);
    transfer_on();
}

/* The depth row y, read without pixel transfer, to 4 decimals (the last
 * bits of a converted depth are the implementation's rounding). */
static void read_depth(const char *name, int y)
{
    GLuint v[8];
    int i;
    transfer_off();
    glReadPixels(0, y, 8, 1, GL_DEPTH_COMPONENT, GL_UNSIGNED_INT, v);
    printf("%s", name);
    for (i = 0; i < 8; i++)
        print_approx(v[i] / 4294967295.0);
    printf("\n");
    show_error(name);
    transfer_on();
}

int main(void)
{
    static const GLubyte ub[8] = {0, 1, 2, 3, 100, 127, 200, 255};
    static const GLbyte b[8] = {0, 1, -1, 5, -100, 127, -128, 64};
    static const GLushort us[8] = {0, 1, 255, 256, 257, 1000, 32768, 65535};
    static const GLshort s[8] = {0, -1, 255, 256, -256, 1000, -32768, 32767};
    static const GLuint ui[8] = {0, 1, 255, 256, 511, 65536, 0x80000000u, 0xffffffffu};
    static const GLint i32[8] = {0, -1, 255, 256, -255, 65537, -2147483647 - 1, 2147483647};
    static const GLfloat f[8] = {0.0f, 0.4f, 0.6f, 1.5f, 2.5f, 254.6f, -3.0f, 300.0f};
    static const GLfloat depth_f[8] = {0.0f, 0.125f, 0.25f, 0.5f, 0.75f, 1.0f, -0.5f, 2.0f};
    static const GLushort depth_us[8] = {0, 1, 256, 32767, 32768, 40000, 65534, 65535};
    static const GLuint depth_ui[8] = {0, 0x01000000u, 0x10000000u, 0x40000000u, 0x7fffffffu,
                                       0x80000000u, 0xc0000000u, 0xffffffffu};
    /* Signed types: no 0 (Mesa maps it to depth 0, table 2.9 to
     * 1/(2^b - 1)). */
    static const GLbyte depth_b[8] = {2, 1, 64, 127, -1, -128, 32, 100};
    static const GLshort depth_s[8] = {2, -1, 255, 256, -256, 1000, -32768, 32767};
    static const GLint depth_i[8] = {1 << 24, -1, 1 << 28, 1 << 30, -255, 65537 << 8, -2147483647 - 1,
                                     2147483647};
    const void *stencil_src[7] = {ub, b, us, s, ui, i32, f};
    const void *depth_src[7] = {ub, depth_b, depth_us, depth_s, depth_ui, depth_i, depth_f};
    GLfloat map[16];
    GLuint umap[4];
    int t, k;

    test_stencil_bits = 8;
    begin_state_test();
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(0, 16, 0, 16, -1, 1);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    glPixelStorei(GL_PACK_ALIGNMENT, 1);

    /* Stencil from each type, row 0; read back in each type. */
    for (t = 0; t < 7; t++) {
        char name[64];
        glClearStencil(0x33);
        glClear(GL_STENCIL_BUFFER_BIT);
        glRasterPos2i(0, 0);
        glDrawPixels(8, 1, GL_STENCIL_INDEX, types[t], stencil_src[t]);
        sprintf(name, "draw.stencil.%s", type_names[t]);
        show_error(name);
        read_stencil(name, 0);
    }
    glRasterPos2i(0, 0);
    glDrawPixels(8, 1, GL_STENCIL_INDEX, GL_UNSIGNED_BYTE, ub);
    read_all("read.stencil", GL_STENCIL_INDEX, 0);

    /* Reading applies index shift and offset, then the stencil map.
     * (Drawing and copying stencil would too, §3.6.5 and §4.3.3, but Mesa
     * 22.3 ignores the transfer state there; and Mesa computes read
     * stencil values in 8 bits, so map entries and results stay below 256
     * here: docs/pixels.md.) */
    glPixelTransferi(GL_INDEX_SHIFT, -1);
    glPixelTransferi(GL_INDEX_OFFSET, 2);
    read_all("read.stencil.shift-1.offset2", GL_STENCIL_INDEX, 0);
    glPixelTransferi(GL_INDEX_SHIFT, 0);
    glPixelTransferi(GL_INDEX_OFFSET, 0);
    for (k = 0; k < 16; k++)
        map[k] = (GLfloat)(15 - k) * 10.0f;
    glPixelMapfv(GL_PIXEL_MAP_S_TO_S, 16, map);
    glPixelTransferi(GL_MAP_STENCIL, GL_TRUE);
    read_all("read.stencil.map16", GL_STENCIL_INDEX, 0);
    umap[0] = 7;
    umap[1] = 200;
    umap[2] = 100;
    umap[3] = 9;
    glPixelMapuiv(GL_PIXEL_MAP_S_TO_S, 4, umap);
    read_all("read.stencil.map4", GL_STENCIL_INDEX, 0);
    glPixelTransferi(GL_MAP_STENCIL, GL_FALSE);
    glClearStencil(0);
    glClear(GL_STENCIL_BUFFER_BIT);
    glStencilMask(0x0f);
    glRasterPos2i(0, 6);
    glDrawPixels(8, 1, GL_STENCIL_INDEX, GL_UNSIGNED_BYTE, ub);
    read_stencil("draw.stencil.writemask0f", 6);
    glStencilMask(0xff);

    /* Copying stencil: plain and zoomed. */
    glRasterPos2i(0, 7);
    glCopyPixels(0, 0, 8, 1, GL_STENCIL);
    show_error("copy.stencil");
    read_stencil("copy.stencil", 7);
    glPixelZoom(2.0f, 2.0f);
    glRasterPos2i(0, 10);
    glCopyPixels(0, 0, 4, 1, GL_STENCIL);
    read_stencil("copy.stencil.zoom2.row10", 10);
    read_stencil("copy.stencil.zoom2.row11", 11);
    read_stencil("copy.stencil.zoom2.row12", 12);
    glPixelZoom(-1.0f, 1.0f);
    glRasterPos2i(8, 13);
    glCopyPixels(0, 0, 8, 1, GL_STENCIL);
    read_stencil("copy.stencil.zoom-1", 13);
    glPixelZoom(1.0f, 1.0f);

    /* Depth from each type, with the depth test off (it still writes:
     * glDrawPixels fragments write depth only with the test on, §4.1.6)
     * and on with GL_ALWAYS. */
    glClearDepth(0.5);
    glClear(GL_DEPTH_BUFFER_BIT);
    glRasterPos2i(0, 0);
    glDrawPixels(8, 1, GL_DEPTH_COMPONENT, GL_FLOAT, depth_f);
    read_depth("draw.depth.test_off", 0);
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_ALWAYS);
    for (t = 0; t < 7; t++) {
        char name[64];
        glClear(GL_DEPTH_BUFFER_BIT);
        glRasterPos2i(0, 0);
        glDrawPixels(8, 1, GL_DEPTH_COMPONENT, types[t], depth_src[t]);
        sprintf(name, "draw.depth.%s", type_names[t]);
        show_error(name);
        read_depth(name, 0);
    }
    glRasterPos2i(0, 0);
    glDrawPixels(8, 1, GL_DEPTH_COMPONENT, GL_FLOAT, depth_f);
    read_all("read.depth", GL_DEPTH_COMPONENT, 0);
    glPixelTransferf(GL_DEPTH_SCALE, 0.5f);
    glPixelTransferf(GL_DEPTH_BIAS, 0.25f);
    read_all("read.depth.scale.5.bias.25", GL_DEPTH_COMPONENT, 0);
    glPixelTransferf(GL_DEPTH_SCALE, 1.0f);
    glPixelTransferf(GL_DEPTH_BIAS, 0.0f);
    glRasterPos2i(0, 3);
    glCopyPixels(0, 0, 8, 1, GL_DEPTH);
    show_error("copy.depth");
    read_depth("copy.depth", 3);
    glPixelZoom(2.0f, 1.0f);
    glRasterPos2i(0, 4);
    glCopyPixels(0, 0, 4, 1, GL_DEPTH);
    read_depth("copy.depth.zoom2", 4);
    glPixelZoom(1.0f, 1.0f);
    /* The depth test applies to copied depth: over a row at 0.5, only the
     * nearer depths land. */
    for (k = 0; k < 8; k++)
        map[k] = 0.5f;
    glRasterPos2i(0, 5);
    glDrawPixels(8, 1, GL_DEPTH_COMPONENT, GL_FLOAT, map);
    glDepthFunc(GL_LESS);
    glCopyPixels(0, 0, 8, 1, GL_DEPTH);
    read_depth("copy.depth.less", 5);
    glDisable(GL_DEPTH_TEST);

    /* Errors. */
    glDrawPixels(1, 1, GL_STENCIL_INDEX, GL_UNSIGNED_SHORT_5_6_5, ub);
    show_error("draw.stencil.565");
    glDrawPixels(1, 1, GL_DEPTH_COMPONENT, GL_BITMAP, ub);
    show_error("draw.depth.bitmap");
    glReadPixels(0, 0, 1, 1, GL_DEPTH_COMPONENT, GL_BITMAP, map);
    show_error("read.depth.bitmap");
    glCopyPixels(0, 0, 1, 1, GL_STENCIL_INDEX);
    show_error("copy.stencil_index");
    glCopyPixels(0, 0, 1, 1, GL_DEPTH_COMPONENT);
    show_error("copy.depth_component");
    glCopyPixels(0, 0, -1, 1, GL_DEPTH);
    show_error("copy.depth.negative");
    return 0;
}
