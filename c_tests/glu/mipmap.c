/* Prints what GLU's image scaling and mipmap builders produce: the bytes
 * gluScaleImage writes for many sizes, formats and types (up and down,
 * non-power-of-two, with pack and unpack modes), the levels
 * gluBuild2DMipmaps / gluBuild2DMipmapLevels and gluBuild1DMipmaps /
 * gluBuild1DMipmapLevels and gluBuild3DMipmapLevels upload (read back
 * with glGetTexImage), and the
 * error codes of bad arguments. Built against SGI's GLU (the system's,
 * over Mesa) and against softgl's, the two listings must be identical. */
#include "../common.h"

static unsigned seed = 12345;
static unsigned next_random(void)
{
    seed = seed * 1103515245u + 12345u;
    return seed >> 8;
}

static unsigned char input[64 * 64 * 16];
static unsigned char output[64 * 64 * 16 + 64];

static void fill_input(size_t n)
{
    size_t i;
    for (i = 0; i < n; i++)
        input[i] = (unsigned char)next_random();
}

static void print_bytes(const unsigned char *p, size_t n)
{
    size_t i;
    for (i = 0; i < n; i++)
        printf("%02x", p[i]);
    printf("\n");
}

static int bytes_per_pixel(GLenum format, GLenum type)
{
    int comps = format == GL_RGBA || format == GL_BGRA ? 4
              : format == GL_RGB || format == GL_BGR ? 3
              : format == GL_LUMINANCE_ALPHA ? 2 : 1;
    switch (type) {
    case GL_UNSIGNED_BYTE: case GL_BYTE: return comps;
    case GL_UNSIGNED_SHORT: case GL_SHORT: return 2 * comps;
    case GL_UNSIGNED_INT: case GL_INT: case GL_FLOAT: return 4 * comps;
    case GL_UNSIGNED_BYTE_3_3_2: case GL_UNSIGNED_BYTE_2_3_3_REV: return 1;
    case GL_UNSIGNED_INT_8_8_8_8: case GL_UNSIGNED_INT_8_8_8_8_REV:
    case GL_UNSIGNED_INT_10_10_10_2: case GL_UNSIGNED_INT_2_10_10_10_REV: return 4;
    default: return 2;
    }
}

/* Floats in [0, 1] (random bytes are not valid floats). */
static void fill_floats(size_t n)
{
    size_t i;
    float *f = (float *)input;
    for (i = 0; i < n; i++)
        f[i] = (float)(next_random() % 1000) / 999.0f;
}

static void scale(GLenum format, GLenum tin, GLenum tout, int win, int hin, int wout, int hout)
{
    size_t in_bytes = (size_t)win * hin * bytes_per_pixel(format, tin) + 64;
    size_t out_bytes = (size_t)wout * hout * bytes_per_pixel(format, tout);
    GLint r;
    if (tin == GL_FLOAT)
        fill_floats(in_bytes / 4);
    else
        fill_input(in_bytes);
    memset(output, 0xa5, sizeof output);
    r = gluScaleImage(format, win, hin, tin, input, wout, hout, tout, output);
    printf("scale %04x %04x->%04x %dx%d->%dx%d: %d ", format, tin, tout, win, hin, wout, hout, r);
    /* Floats are compared as bytes too: the arithmetic is exact. */
    print_bytes(output, out_bytes + 4);
}

static int is_packed(GLenum type)
{
    return type != GL_UNSIGNED_BYTE && type != GL_BYTE && type != GL_UNSIGNED_SHORT && type != GL_SHORT &&
           type != GL_UNSIGNED_INT && type != GL_INT && type != GL_FLOAT;
}

/* Every level of the bound texture, as RGBA bytes; levels built from a
 * packed type are read back in that type (the GL's conversion of packed
 * fields to 8 bits is not what is compared). */
static void show_levels(GLenum target, GLenum format, GLenum type)
{
    int level;
    for (level = 0; level < 16; level++) {
        GLint w = 0, h = 0;
        glGetTexLevelParameteriv(target, level, GL_TEXTURE_WIDTH, &w);
        glGetTexLevelParameteriv(target, level, GL_TEXTURE_HEIGHT, &h);
        if (w == 0)
            break;
        memset(output, 0, sizeof output);
        printf("  level %d %dx%d ", level, w, h);
        if (is_packed(type)) {
            glPixelStorei(GL_PACK_ALIGNMENT, 1);
            glGetTexImage(target, level, format, type, output);
            glPixelStorei(GL_PACK_ALIGNMENT, 4);
            print_bytes(output, (size_t)w * h * bytes_per_pixel(format, type));
        } else {
            glGetTexImage(target, level, GL_RGBA, GL_UNSIGNED_BYTE, output);
            print_bytes(output, (size_t)w * h * 4);
        }
    }
}

static void fresh_texture(GLenum target)
{
    static GLuint name = 0;
    if (name)
        glDeleteTextures(1, &name);
    glGenTextures(1, &name);
    glBindTexture(target, name);
}

static void build2d(GLenum format, GLenum type, int w, int h)
{
    GLint r;
    size_t n = (size_t)w * h * bytes_per_pixel(format, type) + 64;
    if (type == GL_FLOAT)
        fill_floats(n / 4);
    else
        fill_input(n);
    fresh_texture(GL_TEXTURE_2D);
    r = gluBuild2DMipmaps(GL_TEXTURE_2D, GL_RGBA8, w, h, format, type, input);
    printf("build2d %04x %04x %dx%d: %d\n", format, type, w, h, r);
    show_levels(GL_TEXTURE_2D, format, type);
}

static void build2d_levels(GLenum format, GLenum type, int w, int h, int user, int base, int max)
{
    GLint r;
    fill_input((size_t)w * h * bytes_per_pixel(format, type) + 64);
    fresh_texture(GL_TEXTURE_2D);
    r = gluBuild2DMipmapLevels(GL_TEXTURE_2D, GL_RGBA8, w, h, format, type, user, base, max, input);
    printf("build2dlevels %04x %04x %dx%d %d %d %d: %d\n", format, type, w, h, user, base, max, r);
    show_levels(GL_TEXTURE_2D, format, type);
}

static void build1d(GLenum format, GLenum type, int w)
{
    GLint r;
    fill_input((size_t)w * bytes_per_pixel(format, type) + 64);
    fresh_texture(GL_TEXTURE_1D);
    r = gluBuild1DMipmaps(GL_TEXTURE_1D, GL_RGBA8, w, format, type, input);
    printf("build1d %04x %04x %d: %d\n", format, type, w, r);
    show_levels(GL_TEXTURE_1D, format, type);
}

/* The levels of the bound 3D texture, as show_levels prints them. */
static void show_levels_3d(GLenum format, GLenum type)
{
    int level;
    for (level = 0; level < 16; level++) {
        GLint w = 0, h = 0, d = 0;
        size_t n;
        glGetTexLevelParameteriv(GL_TEXTURE_3D, level, GL_TEXTURE_WIDTH, &w);
        glGetTexLevelParameteriv(GL_TEXTURE_3D, level, GL_TEXTURE_HEIGHT, &h);
        glGetTexLevelParameteriv(GL_TEXTURE_3D, level, GL_TEXTURE_DEPTH, &d);
        if (w == 0)
            break;
        memset(output, 0, sizeof output);
        printf("  level %d %dx%dx%d ", level, w, h, d);
        glPixelStorei(GL_PACK_ALIGNMENT, 1);
        if (is_packed(type)) {
            glGetTexImage(GL_TEXTURE_3D, level, format, type, output);
            n = (size_t)w * h * d * bytes_per_pixel(format, type);
        } else {
            glGetTexImage(GL_TEXTURE_3D, level, GL_RGBA, GL_UNSIGNED_BYTE, output);
            n = (size_t)w * h * d * 4;
        }
        glPixelStorei(GL_PACK_ALIGNMENT, 4);
        print_bytes(output, n);
    }
}

static void build3d_levels(GLenum format, GLenum type, int w, int h, int d, int user, int base, int max)
{
    GLint r;
    size_t n = (size_t)w * (h + 2) * (d + 1) * bytes_per_pixel(format, type) + 64;
    if (type == GL_FLOAT)
        fill_floats(n / 4);
    else
        fill_input(n);
    fresh_texture(GL_TEXTURE_3D);
    r = gluBuild3DMipmapLevels(GL_TEXTURE_3D, GL_RGBA8, w, h, d, format, type, user, base, max, input);
    printf("build3dlevels %04x %04x %dx%dx%d %d %d %d: %d\n", format, type, w, h, d, user, base, max, r);
    show_levels_3d(format, type);
}

/* gluBuild3DMipmaps: the nearest power-of-two size the 3D proxy takes,
 * the volume box-filtered to it when it is not that size, then halved. */
static void build3d(GLenum format, GLenum type, int w, int h, int d)
{
    GLint r;
    size_t n = (size_t)w * (h + 2) * (d + 1) * bytes_per_pixel(format, type) + 64;
    if (type == GL_FLOAT)
        fill_floats(n / 4);
    else
        fill_input(n);
    fresh_texture(GL_TEXTURE_3D);
    r = gluBuild3DMipmaps(GL_TEXTURE_3D, GL_RGBA8, w, h, d, format, type, input);
    printf("build3d %04x %04x %dx%dx%d: %d\n", format, type, w, h, d, r);
    show_levels_3d(format, type);
}

int main(void)
{
    static const GLenum plain[] = {GL_UNSIGNED_BYTE, GL_BYTE, GL_UNSIGNED_SHORT, GL_SHORT,
                                   GL_UNSIGNED_INT, GL_INT, GL_FLOAT};
    static const GLenum formats[] = {GL_RGBA, GL_RGB, GL_LUMINANCE, GL_LUMINANCE_ALPHA, GL_BGRA, GL_ALPHA};
    static const int sizes[][4] = {{4, 4, 2, 2}, {5, 3, 8, 8}, {7, 5, 3, 2}, {1, 9, 4, 4},
                                   {16, 16, 5, 7}, {3, 3, 3, 3}, {10, 1, 4, 1}, {6, 6, 12, 12}};
    size_t f, t, s;
    begin_state_test();

    /* gluScaleImage: every plain type in and out, formats, sizes. */
    for (f = 0; f < sizeof formats / sizeof formats[0]; f++)
        for (t = 0; t < sizeof plain / sizeof plain[0]; t++)
            for (s = 0; s < sizeof sizes / sizeof sizes[0]; s++)
                scale(formats[f], plain[t], plain[(t + s) % 7], sizes[s][0], sizes[s][1], sizes[s][2], sizes[s][3]);
    /* Packed types (their formats). */
    scale(GL_RGB, GL_UNSIGNED_BYTE_3_3_2, GL_UNSIGNED_SHORT_5_6_5, 5, 4, 3, 3);
    scale(GL_RGB, GL_UNSIGNED_SHORT_5_6_5_REV, GL_UNSIGNED_BYTE_2_3_3_REV, 6, 3, 4, 4);
    scale(GL_RGBA, GL_UNSIGNED_SHORT_4_4_4_4, GL_UNSIGNED_INT_8_8_8_8_REV, 5, 5, 2, 3);
    scale(GL_BGRA, GL_UNSIGNED_SHORT_1_5_5_5_REV, GL_UNSIGNED_INT_2_10_10_10_REV, 4, 6, 7, 3);
    scale(GL_RGBA, GL_UNSIGNED_INT_10_10_10_2, GL_UNSIGNED_SHORT_5_5_5_1, 3, 7, 6, 2);
    /* Unpack and pack modes. */
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    glPixelStorei(GL_UNPACK_ROW_LENGTH, 9);
    glPixelStorei(GL_UNPACK_SKIP_ROWS, 2);
    glPixelStorei(GL_UNPACK_SKIP_PIXELS, 3);
    glPixelStorei(GL_PACK_ALIGNMENT, 8);
    scale(GL_RGB, GL_UNSIGNED_BYTE, GL_UNSIGNED_BYTE, 5, 4, 3, 5);
    glPixelStorei(GL_UNPACK_SWAP_BYTES, GL_TRUE);
    glPixelStorei(GL_PACK_SWAP_BYTES, GL_TRUE);
    scale(GL_RGBA, GL_UNSIGNED_SHORT, GL_UNSIGNED_INT, 5, 4, 3, 2);
    glPixelStorei(GL_UNPACK_SWAP_BYTES, GL_FALSE);
    glPixelStorei(GL_PACK_SWAP_BYTES, GL_FALSE);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 4);
    glPixelStorei(GL_UNPACK_ROW_LENGTH, 0);
    glPixelStorei(GL_UNPACK_SKIP_ROWS, 0);
    glPixelStorei(GL_UNPACK_SKIP_PIXELS, 0);
    glPixelStorei(GL_PACK_ALIGNMENT, 4);
    /* Errors. */
    printf("scale errors %d %d %d %d %d\n",
           gluScaleImage(GL_RGBA, -1, 2, GL_UNSIGNED_BYTE, input, 2, 2, GL_UNSIGNED_BYTE, output),
           gluScaleImage(GL_RGBA, 0, 2, GL_UNSIGNED_BYTE, input, 2, 2, 0x1234, output),
           gluScaleImage(0x1234, 2, 2, GL_UNSIGNED_BYTE, input, 2, 2, GL_UNSIGNED_BYTE, output),
           gluScaleImage(GL_RGBA, 2, 2, GL_UNSIGNED_BYTE_3_3_2, input, 2, 2, GL_UNSIGNED_BYTE, output),
           gluScaleImage(GL_RGB, 2, 2, GL_UNSIGNED_BYTE, input, 2, 2, GL_UNSIGNED_SHORT_4_4_4_4, output));

    /* gluBuild2DMipmaps: power-of-two and not, formats, ubyte and others. */
    build2d(GL_RGBA, GL_UNSIGNED_BYTE, 8, 8);
    build2d(GL_RGBA, GL_UNSIGNED_BYTE, 8, 2);
    build2d(GL_RGBA, GL_UNSIGNED_BYTE, 1, 4);
    build2d(GL_RGBA, GL_UNSIGNED_BYTE, 13, 7);
    build2d(GL_RGBA, GL_UNSIGNED_BYTE, 5, 11);
    build2d(GL_RGB, GL_UNSIGNED_BYTE, 12, 6);
    build2d(GL_RGB, GL_UNSIGNED_BYTE, 16, 4);
    build2d(GL_LUMINANCE, GL_UNSIGNED_BYTE, 20, 12);
    build2d(GL_LUMINANCE_ALPHA, GL_UNSIGNED_BYTE, 9, 9);
    build2d(GL_BGRA, GL_UNSIGNED_BYTE, 6, 10);
    build2d(GL_RGBA, GL_UNSIGNED_SHORT, 7, 7);
    build2d(GL_RGBA, GL_FLOAT, 6, 5);
    build2d(GL_RGBA, GL_UNSIGNED_SHORT_4_4_4_4, 8, 4);
    build2d(GL_RGBA, GL_UNSIGNED_INT_8_8_8_8_REV, 12, 12);
    build2d(GL_RGB, GL_UNSIGNED_SHORT_5_6_5, 4, 8);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    glPixelStorei(GL_UNPACK_ROW_LENGTH, 11);
    glPixelStorei(GL_UNPACK_SKIP_PIXELS, 2);
    glPixelStorei(GL_UNPACK_SKIP_ROWS, 1);
    build2d(GL_RGBA, GL_UNSIGNED_BYTE, 8, 8);
    build2d(GL_RGBA, GL_UNSIGNED_BYTE, 7, 6);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 4);
    glPixelStorei(GL_UNPACK_ROW_LENGTH, 0);
    glPixelStorei(GL_UNPACK_SKIP_PIXELS, 0);
    glPixelStorei(GL_UNPACK_SKIP_ROWS, 0);
    {
        GLint a = 0;
        glGetIntegerv(GL_UNPACK_ALIGNMENT, &a);
        printf("unpack alignment restored %d\n", a);
    }
    /* Levels: a subrange, a user level, illegal ranges. */
    build2d_levels(GL_RGBA, GL_UNSIGNED_BYTE, 8, 8, 0, 1, 2);
    build2d_levels(GL_RGBA, GL_UNSIGNED_BYTE, 4, 2, 1, 1, 3);
    build2d_levels(GL_RGBA, GL_UNSIGNED_BYTE, 6, 4, 0, 0, 1);
    build2d_levels(GL_RGBA, GL_UNSIGNED_BYTE, 4, 4, 0, 2, 1);
    build2d_levels(GL_RGBA, GL_UNSIGNED_BYTE, 4, 4, 0, 0, 3);
    /* Errors. */
    printf("build2d errors %d %d %d %d %d\n",
           gluBuild2DMipmaps(GL_TEXTURE_2D, GL_RGBA, 0, 4, GL_RGBA, GL_UNSIGNED_BYTE, input),
           gluBuild2DMipmaps(GL_TEXTURE_2D, GL_RGBA, 4, 4, 0x1234, GL_UNSIGNED_BYTE, input),
           gluBuild2DMipmaps(GL_TEXTURE_2D, GL_RGBA, 4, 4, GL_RGBA, 0x1234, input),
           gluBuild2DMipmaps(GL_TEXTURE_2D, GL_RGBA, 4, 4, GL_STENCIL_INDEX, GL_UNSIGNED_BYTE, input),
           gluBuild2DMipmaps(GL_TEXTURE_2D, GL_RGBA, 4, 4, GL_RGB, GL_UNSIGNED_SHORT_4_4_4_4, input));

    /* 1D: the 16-bit path. */
    build1d(GL_RGBA, GL_UNSIGNED_BYTE, 8);
    build1d(GL_RGBA, GL_UNSIGNED_BYTE, 13);
    build1d(GL_RGB, GL_UNSIGNED_BYTE, 6);
    build1d(GL_LUMINANCE, GL_UNSIGNED_BYTE, 33);
    printf("build1d errors %d %d\n",
           gluBuild1DMipmaps(GL_TEXTURE_1D, GL_RGBA, 0, GL_RGBA, GL_UNSIGNED_BYTE, input),
           gluBuild1DMipmapLevels(GL_TEXTURE_1D, GL_RGBA, 6, GL_RGBA, GL_UNSIGNED_BYTE, 0, 0, 1, input));

    /* 3D levels: full blocks, slices where a dimension is 1, unequal and
     * non-power-of-two sizes, plain and packed types, unpack modes. Rows
     * of the smaller levels stay 4-byte multiples (or the alignment is 1):
     * SGI uploads them under the caller's alignment. Byte-swapped data
     * and odd widths above a depth of 1 are left out too: SGI's 3D halving
     * reads swapped elements in native order on little-endian machines,
     * and an odd width shifts its later blocks by a texel. */
    build3d_levels(GL_RGBA, GL_UNSIGNED_BYTE, 4, 4, 4, 0, 0, 2);
    build3d_levels(GL_RGBA, GL_UNSIGNED_BYTE, 2, 8, 4, 0, 0, 3);
    build3d_levels(GL_RGBA, GL_UNSIGNED_BYTE, 1, 1, 8, 0, 0, 3);
    build3d_levels(GL_RGBA, GL_UNSIGNED_BYTE, 6, 4, 2, 0, 0, 1);
    build3d_levels(GL_RGBA, GL_SHORT, 1, 4, 4, 0, 0, 2);
    build3d_levels(GL_RGBA, GL_FLOAT, 4, 2, 8, 1, 1, 3);
    build3d_levels(GL_RGBA, GL_UNSIGNED_INT, 2, 2, 2, 0, 0, 1);
    build3d_levels(GL_LUMINANCE_ALPHA, GL_UNSIGNED_BYTE, 4, 2, 2, 0, 0, 2);
    build3d_levels(GL_RGBA, GL_UNSIGNED_SHORT_4_4_4_4, 4, 4, 2, 0, 0, 2);
    build3d_levels(GL_BGRA, GL_UNSIGNED_INT_8_8_8_8_REV, 4, 2, 4, 0, 1, 2);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    build3d_levels(GL_LUMINANCE, GL_UNSIGNED_BYTE, 8, 1, 4, 0, 0, 3);
    build3d_levels(GL_LUMINANCE, GL_INT, 2, 2, 4, 0, 0, 2);
    build3d_levels(GL_RGB, GL_UNSIGNED_SHORT_5_6_5, 2, 2, 4, 0, 0, 2);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 4);
    glPixelStorei(GL_UNPACK_SKIP_IMAGES, 1);
    glPixelStorei(GL_UNPACK_SKIP_PIXELS, 1);
    build3d_levels(GL_RGBA, GL_UNSIGNED_BYTE, 2, 2, 4, 0, 0, 2);
    glPixelStorei(GL_UNPACK_SKIP_IMAGES, 0);
    glPixelStorei(GL_UNPACK_SKIP_PIXELS, 0);
    printf("build3dlevels errors %d %d %d %d %d %d\n",
           gluBuild3DMipmapLevels(GL_TEXTURE_3D, GL_RGBA, 4, 0, 4, GL_RGBA, GL_UNSIGNED_BYTE, 0, 0, 0, input),
           gluBuild3DMipmapLevels(GL_TEXTURE_3D, GL_RGBA, 4, 4, 4, GL_COLOR_INDEX, GL_BITMAP, 0, 0, 0, input),
           gluBuild3DMipmapLevels(GL_TEXTURE_3D, GL_RGBA, 4, 4, 4, 0x1234, GL_UNSIGNED_BYTE, 0, 0, 0, input),
           gluBuild3DMipmapLevels(GL_TEXTURE_3D, GL_RGBA, 4, 4, 4, GL_RGB, GL_UNSIGNED_SHORT_4_4_4_4, 0, 0, 0, input),
           gluBuild3DMipmapLevels(GL_TEXTURE_3D, GL_RGBA, 4, 4, 4, GL_RGBA, GL_UNSIGNED_BYTE, 0, 0, 3, input),
           gluBuild3DMipmapLevels(GL_TEXTURE_3D, GL_RGBA, 3, 5, 6, GL_RGBA, GL_UNSIGNED_BYTE, 0, 0, 0, input));
    /* gluBuild3DMipmaps on power-of-two and other volumes, with the
     * pairs above; the same limits on row sizes and swapping apply, and
     * no rescaled volume is one row high and deeper than 2: SGI's halving
     * then keeps the first level's image size and reads past the level. */
    build3d(GL_RGBA, GL_UNSIGNED_BYTE, 4, 4, 4);
    build3d(GL_RGBA, GL_UNSIGNED_BYTE, 5, 3, 6);
    build3d(GL_RGBA, GL_UNSIGNED_BYTE, 3, 3, 3);
    build3d(GL_RGBA, GL_UNSIGNED_BYTE, 1, 1, 5);
    build3d(GL_RGBA, GL_SHORT, 1, 5, 3);
    build3d(GL_RGBA, GL_FLOAT, 6, 2, 5);
    build3d(GL_RGBA, GL_UNSIGNED_INT, 3, 2, 2);
    build3d(GL_LUMINANCE_ALPHA, GL_UNSIGNED_BYTE, 6, 2, 3);
    build3d(GL_RGBA, GL_UNSIGNED_SHORT_4_4_4_4, 5, 4, 2);
    build3d(GL_BGRA, GL_UNSIGNED_INT_8_8_8_8_REV, 3, 2, 4);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    build3d(GL_LUMINANCE, GL_UNSIGNED_BYTE, 7, 2, 3);
    build3d(GL_LUMINANCE, GL_INT, 3, 3, 4);
    build3d(GL_RGB, GL_UNSIGNED_SHORT_5_6_5, 3, 2, 4);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 4);
    glPixelStorei(GL_UNPACK_SKIP_IMAGES, 1);
    glPixelStorei(GL_UNPACK_SKIP_PIXELS, 1);
    build3d(GL_RGBA, GL_UNSIGNED_BYTE, 3, 2, 4);
    build3d(GL_RGBA, GL_UNSIGNED_BYTE, 2, 2, 4);
    glPixelStorei(GL_UNPACK_SKIP_IMAGES, 0);
    glPixelStorei(GL_UNPACK_SKIP_PIXELS, 0);
    printf("build3d errors %d %d %d %d %d\n",
           gluBuild3DMipmaps(GL_TEXTURE_3D, GL_RGBA, 4, 0, 4, GL_RGBA, GL_UNSIGNED_BYTE, input),
           gluBuild3DMipmaps(GL_TEXTURE_3D, GL_RGBA, 4, 4, -1, GL_RGBA, GL_UNSIGNED_BYTE, input),
           gluBuild3DMipmaps(GL_TEXTURE_3D, GL_RGBA, 4, 4, 4, GL_COLOR_INDEX, GL_BITMAP, input),
           gluBuild3DMipmaps(GL_TEXTURE_3D, GL_RGBA, 4, 4, 4, 0x1234, GL_UNSIGNED_BYTE, input),
           gluBuild3DMipmaps(GL_TEXTURE_3D, GL_RGBA, 4, 4, 4, GL_RGB, GL_UNSIGNED_SHORT_4_4_4_4, input));
    printf("gl error %d\n", (int)glGetError());
    return 0;
}
