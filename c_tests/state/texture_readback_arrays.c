/* What piglit's GL 1.x tests check of texture images, vertex arrays and a
 * few queries: glGetTexImage's luminance (red alone, for RGBA images too)
 * and depth precision, colour-index texture images through the index maps,
 * the border colour taken in the texture's base format, glCopyTexImage's
 * internal formats (1-4 refused, the generic compressed ones accepted),
 * glMultiDrawArrays with a bad count, the current colour after
 * glDrawArrays with a colour array, BGRA colour arrays, the EXT vertex-array
 * entry points, GL_GENERATE_MIPMAP_HINT and OES_read_format. */
#define GL_GLEXT_PROTOTYPES
#include "../common.h"
#include <GL/glext.h>

#ifndef GL_TEXTURE_STENCIL_SIZE
#define GL_TEXTURE_STENCIL_SIZE 0x88F1
#endif
#ifndef GL_IMPLEMENTATION_COLOR_READ_TYPE_OES
#define GL_IMPLEMENTATION_COLOR_READ_TYPE_OES 0x8B9A
#define GL_IMPLEMENTATION_COLOR_READ_FORMAT_OES 0x8B9B
#endif

static void print_floats(const char *name, const GLfloat *v, int n)
{
    int i;
    printf("%s", name);
    for (i = 0; i < n; i++)
        print_approx(v[i]);
    printf("\n");
}

/* The colour of pixel (x, y) of the colour buffer. */
static void show_pixel(const char *name, int x, int y)
{
    GLubyte p[4];
    glReadPixels(x, y, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, p);
    printf("%s %d %d %d %d\n", name, p[0], p[1], p[2], p[3]);
}

static void getteximage_luminance(void)
{
    static const GLfloat rgba[4] = {0.5f, 0.25f, 0.125f, 1.0f};
    static const GLfloat lum[4] = {0.25f, 0.25f, 0.25f, 0.25f};
    GLfloat out[16];
    GLuint tex;
    glGenTextures(1, &tex);
    glBindTexture(GL_TEXTURE_2D, tex);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 1, 1, 0, GL_RGBA, GL_FLOAT, rgba);
    memset(out, 0, sizeof out);
    glGetTexImage(GL_TEXTURE_2D, 0, GL_LUMINANCE, GL_FLOAT, out);
    print_floats("rgba_as_luminance", out, 1);
    glGetTexImage(GL_TEXTURE_2D, 0, GL_LUMINANCE_ALPHA, GL_FLOAT, out);
    print_floats("rgba_as_luminance_alpha", out, 2);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_LUMINANCE, 2, 2, 0, GL_LUMINANCE, GL_FLOAT, lum);
    glGetTexImage(GL_TEXTURE_2D, 0, GL_RGBA, GL_FLOAT, out);
    print_floats("luminance_as_rgba", out, 4);
    glGetTexImage(GL_TEXTURE_2D, 0, GL_LUMINANCE, GL_FLOAT, out);
    print_floats("luminance_as_luminance", out, 4);
    show_error("getteximage_luminance");
    glDeleteTextures(1, &tex);
}

static void depth_texture_precision(void)
{
    GLfloat in[31], out[31];
    GLint stencil = -1;
    GLuint tex;
    int i;
    for (i = 0; i < 31; i++)
        in[i] = (GLfloat)i / 30.0f;
    glGenTextures(1, &tex);
    glBindTexture(GL_TEXTURE_1D, tex);
    glTexImage1D(GL_TEXTURE_1D, 0, GL_DEPTH_COMPONENT, 31, 0, GL_DEPTH_COMPONENT, GL_FLOAT, in);
    glGetTexImage(GL_TEXTURE_1D, 0, GL_DEPTH_COMPONENT, GL_FLOAT, out);
    printf("depth_texels");
    for (i = 1; i < 31; i += 7)
        printf(" %.5f", out[i]);
    printf("\n");
    glGetTexLevelParameteriv(GL_TEXTURE_1D, 0, GL_TEXTURE_STENCIL_SIZE, &stencil);
    printf("depth_texture.stencil_size %d\n", stencil);
    show_error("depth_texture");
    glDeleteTextures(1, &tex);
}

static void color_index_texture(void)
{
    static const GLfloat r[2] = {0, 1}, g[2] = {0, 0}, b[2] = {1, 0}, a[2] = {1, 0.5f};
    static const GLubyte bits[1] = {0x40};
    static const GLubyte indices[4] = {0, 1, 2, 3};
    GLubyte out[16];
    GLfloat fout[4];
    GLuint tex;
    glPixelMapfv(GL_PIXEL_MAP_I_TO_R, 2, r);
    glPixelMapfv(GL_PIXEL_MAP_I_TO_G, 2, g);
    glPixelMapfv(GL_PIXEL_MAP_I_TO_B, 2, b);
    glPixelMapfv(GL_PIXEL_MAP_I_TO_A, 2, a);
    glGenTextures(1, &tex);
    glBindTexture(GL_TEXTURE_2D, tex);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 2, 1, 0, GL_COLOR_INDEX, GL_BITMAP, bits);
    show_error("color_index.bitmap");
    glGetTexImage(GL_TEXTURE_2D, 0, GL_RGBA, GL_UNSIGNED_BYTE, out);
    printf("color_index.bitmap_texels %d %d %d %d %d %d %d %d\n", out[0], out[1], out[2], out[3], out[4], out[5],
           out[6], out[7]);
    /* Indices beyond the map wrap around its size; an index shift first. */
    glPixelTransferi(GL_INDEX_SHIFT, 1);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 4, 1, 0, GL_COLOR_INDEX, GL_UNSIGNED_BYTE, indices);
    glPixelTransferi(GL_INDEX_SHIFT, 0);
    glGetTexImage(GL_TEXTURE_2D, 0, GL_RGBA, GL_UNSIGNED_BYTE, out);
    printf("color_index.ubyte_texels %d %d %d %d %d %d %d %d\n", out[0], out[1], out[2], out[3], out[4], out[5],
           out[6], out[7]);
    show_error("color_index.ubyte");
    glGetTexImage(GL_TEXTURE_2D, 0, GL_COLOR_INDEX, GL_FLOAT, fout);
    show_error("color_index.getteximage");
    glDeleteTextures(1, &tex);
}

static void copyteximage_formats(void)
{
    static const GLenum formats[] = {1, 2, 3, 4, GL_COMPRESSED_RGB, GL_COMPRESSED_RGBA, GL_COMPRESSED_ALPHA,
                                     GL_COMPRESSED_LUMINANCE, GL_COMPRESSED_LUMINANCE_ALPHA,
                                     GL_COMPRESSED_INTENSITY};
    GLuint tex;
    unsigned i;
    char name[64];
    glGenTextures(1, &tex);
    glBindTexture(GL_TEXTURE_2D, tex);
    for (i = 0; i < sizeof formats / sizeof formats[0]; i++) {
        glCopyTexImage2D(GL_TEXTURE_2D, 0, formats[i], 0, 0, 4, 4, 0);
        sprintf(name, "copyteximage2d.0x%04x", formats[i]);
        show_error(name);
        glCopyTexImage1D(GL_TEXTURE_1D, 0, formats[i], 0, 0, 4, 0);
        sprintf(name, "copyteximage1d.0x%04x", formats[i]);
        show_error(name);
    }
    glTexImage2D(GL_TEXTURE_2D, 0, GL_COMPRESSED_RGBA, 1, 1, 0, GL_RGBA, GL_UNSIGNED_BYTE, NULL);
    show_error("teximage2d.compressed_rgba");
    glDeleteTextures(1, &tex);
}

/* A texture of one texel sampled entirely from the border (GL_CLAMP_TO_BORDER
 * far outside), drawn with GL_REPLACE. */
static void border_color(GLenum internal, const char *name)
{
    static const GLfloat border[4] = {0.2f, 0.4f, 0.6f, 0.8f};
    static const GLubyte texel[4] = {255, 255, 255, 255};
    GLuint tex;
    glGenTextures(1, &tex);
    glBindTexture(GL_TEXTURE_2D, tex);
    glTexImage2D(GL_TEXTURE_2D, 0, internal, 1, 1, 0, GL_RGBA, GL_UNSIGNED_BYTE, texel);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_BORDER);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_BORDER);
    glTexParameterfv(GL_TEXTURE_2D, GL_TEXTURE_BORDER_COLOR, border);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE);
    glColor4f(0.9f, 0.9f, 0.9f, 0.9f);
    glEnable(GL_TEXTURE_2D);
    glClearColor(0, 0, 0, 0);
    glClear(GL_COLOR_BUFFER_BIT);
    glBegin(GL_QUADS);
    glTexCoord2f(5, 5);
    glVertex2f(-1, -1);
    glTexCoord2f(6, 5);
    glVertex2f(1, -1);
    glTexCoord2f(6, 6);
    glVertex2f(1, 1);
    glTexCoord2f(5, 6);
    glVertex2f(-1, 1);
    glEnd();
    glDisable(GL_TEXTURE_2D);
    show_pixel(name, 8, 8);
    show_error(name);
    glDeleteTextures(1, &tex);
}

static const GLfloat quad[8] = {-1, -1, 1, -1, 1, 1, -1, 1};

static void arrays(void)
{
    /* One colour at every vertex (the drivers split quads differently). */
    static const GLubyte colors[16] = {10, 20, 30, 40, 10, 20, 30, 40, 10, 20, 30, 40, 10, 20, 30, 40};
    static const GLubyte fourth[16] = {0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 200, 100, 50, 25};
    static const GLint first[2] = {0, 0};
    static const GLsizei count[2] = {4, -1};
    GLint size = 0;
    glColor4f(0.25f, 0.5f, 0.75f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    glEnableClientState(GL_VERTEX_ARRAY);
    glVertexPointer(2, GL_FLOAT, 0, quad);
    /* One bad count: nothing is drawn. */
    glMultiDrawArrays(GL_QUADS, first, count, 2);
    show_error("multidrawarrays.negative_count");
    show_pixel("multidrawarrays.negative_count.pixel", 8, 8);
    /* A colour array leaves the current colour as it was (Mesa). */
    glEnableClientState(GL_COLOR_ARRAY);
    glColorPointer(4, GL_UNSIGNED_BYTE, 0, colors);
    glDrawArrays(GL_QUADS, 0, 4);
    show_pixel("drawarrays.color_array.pixel", 12, 3);
    SHOW_GET_APPROX(GL_CURRENT_COLOR, 4);
    /* Nor the materials GL_COLOR_MATERIAL tracks, nor from a display list;
     * glArrayElement sets both, as glColor does. */
    {
        GLfloat m[4];
        GLuint list = glGenLists(1);
        glEnable(GL_COLOR_MATERIAL);
        glColor4f(0.25f, 0.5f, 0.75f, 1.0f);
        glDrawArrays(GL_QUADS, 0, 4);
        glGetMaterialfv(GL_FRONT, GL_DIFFUSE, m);
        print_floats("drawarrays.color_material.diffuse", m, 4);
        glNewList(list, GL_COMPILE);
        glDrawArrays(GL_QUADS, 0, 4);
        glEndList();
        glCallList(list);
        SHOW_GET_APPROX(GL_CURRENT_COLOR, 4);
        glGetMaterialfv(GL_FRONT, GL_DIFFUSE, m);
        print_floats("calllist.color_material.diffuse", m, 4);
        glColorPointer(4, GL_UNSIGNED_BYTE, 0, fourth);
        glBegin(GL_POINTS);
        glArrayElement(3);
        glEnd();
        glColorPointer(4, GL_UNSIGNED_BYTE, 0, colors);
        SHOW_GET_APPROX(GL_CURRENT_COLOR, 4);
        glGetMaterialfv(GL_FRONT, GL_DIFFUSE, m);
        print_floats("arrayelement.color_material.diffuse", m, 4);
        glDisable(GL_COLOR_MATERIAL);
        glDeleteLists(list, 1);
        show_error("color_material");
    }
    /* BGRA colours: bytes B, G, R, A. */
    glColorPointer(GL_BGRA, GL_UNSIGNED_BYTE, 0, colors);
    show_error("colorpointer.bgra");
    glGetIntegerv(GL_COLOR_ARRAY_SIZE, &size);
    printf("colorpointer.bgra.size 0x%04x\n", size);
    glDrawArrays(GL_QUADS, 0, 4);
    show_pixel("colorpointer.bgra.pixel", 12, 3);
    glColorPointer(GL_BGRA, GL_FLOAT, 0, colors);
    show_error("colorpointer.bgra_float");
    glColorPointer(GL_BGRA, GL_UNSIGNED_BYTE, 0, colors);
    glSecondaryColorPointer(GL_BGRA, GL_UNSIGNED_BYTE, 0, colors);
    show_error("secondarycolorpointer.bgra");
    glNormalPointer(GL_BGRA, 0, colors);
    show_error("normalpointer.bgra");
    /* The EXT_vertex_array names (their count is ignored). */
    glColorPointerEXT(3, GL_UNSIGNED_BYTE, 4, 4, colors);
    glVertexPointerEXT(2, GL_FLOAT, 0, 4, quad);
    glDrawArraysEXT(GL_QUADS, 0, 4);
    show_pixel("colorpointerext.pixel", 12, 3);
    glGetIntegerv(GL_COLOR_ARRAY_STRIDE, &size);
    printf("colorpointerext.stride %d\n", size);
    show_error("vertex_array_ext");
    glDisableClientState(GL_COLOR_ARRAY);
    glDisableClientState(GL_VERTEX_ARRAY);
}

int main(void)
{
    begin_state_test();
    getteximage_luminance();
    depth_texture_precision();
    color_index_texture();
    copyteximage_formats();
    border_color(GL_ALPHA8, "border.alpha");
    border_color(GL_LUMINANCE8, "border.luminance");
    border_color(GL_INTENSITY8, "border.intensity");
    border_color(GL_LUMINANCE8_ALPHA8, "border.luminance_alpha");
    border_color(GL_RGB8, "border.rgb");
    border_color(GL_RGBA8, "border.rgba");
    arrays();
    glHint(GL_GENERATE_MIPMAP_HINT, GL_NICEST);
    SHOW_GET(GL_GENERATE_MIPMAP_HINT, 1);
    SHOW_GET(GL_IMPLEMENTATION_COLOR_READ_FORMAT_OES, 1);
    SHOW_GET(GL_IMPLEMENTATION_COLOR_READ_TYPE_OES, 1);
    return end_state_test();
}
