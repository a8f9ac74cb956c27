/*
 * common.h - set-up shared by the softgl C test programs.
 *
 * Rendering programs:
 *     int main(int argc, char **argv) {
 *         begin_test(argc, argv, 128, 128);   off-screen OSMesa context
 *         ... draw ...
 *         return end_test();                   glFinish, write argv[1]
 *     }
 * The image is written as a PAM file (P7, RGB_ALPHA, 8 bits), top row first.
 * end_test() fails (exit status 3) when a GL error is pending, so a program
 * cannot silently depend on a call that GL rejected.
 *
 * State programs print "name value" lines on stdout; see show_error() and
 * the show_* helpers.
 */
#ifndef SOFTGL_C_TESTS_COMMON_H
#define SOFTGL_C_TESTS_COMMON_H

#include <GL/osmesa.h>
#include <GL/gl.h>
#include <GL/glu.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#ifndef M_PI
#define M_PI 3.14159265358979323846
#endif

static OSMesaContext test_ctx;
/* Stencil bits of the test context (begin_stencil_test sets 8). */
static int test_stencil_bits;
static GLubyte *test_buffer;
static int test_width, test_height;
static const char *test_output;

/* Creates an RGBA context with a 24-bit depth buffer (and `accum_bits` of
 * accumulation buffer) and makes it current on a w x h buffer. */
static void make_test_context(int w, int h, int accum_bits)
{
    test_ctx = OSMesaCreateContextExt(OSMESA_RGBA, 24, test_stencil_bits, accum_bits, NULL);
    if (!test_ctx) {
        fprintf(stderr, "OSMesaCreateContextExt failed\n");
        exit(1);
    }
    test_width = w;
    test_height = h;
    test_buffer = calloc((size_t)w * h, 4);
    if (!test_buffer || !OSMesaMakeCurrent(test_ctx, test_buffer, GL_UNSIGNED_BYTE, w, h)) {
        fprintf(stderr, "OSMesaMakeCurrent failed\n");
        exit(1);
    }
}

/* Reads the output path from the command line. */
static void take_output_path(int argc, char **argv)
{
    if (argc < 2) {
        fprintf(stderr, "usage: %s OUTPUT.pam\n", argv[0]);
        exit(2);
    }
    test_output = argv[1];
}

/* The context of a rendering test: w x h, depth, no accumulation buffer.
 * The viewport is the whole buffer. */
static void begin_test(int argc, char **argv, int w, int h)
{
    take_output_path(argc, argv);
    make_test_context(w, h, 0);
}

/* Creates the context for a program that only prints state (a tiny buffer). */
static void begin_state_test(void)
{
    make_test_context(16, 16, 0);
}

/* begin_test with a 16-bit accumulation buffer as well. */
static void begin_accum_test(int argc, char **argv, int w, int h)
{
    take_output_path(argc, argv);
    make_test_context(w, h, 16);
}

/* begin_test with an 8-bit stencil buffer as well. */
static void begin_stencil_test(int argc, char **argv, int w, int h)
{
    take_output_path(argc, argv);
    test_stencil_bits = 8;
    make_test_context(w, h, 0);
}

/* Writes w x h RGBA pixels, given bottom row first (as GL stores them), to a
 * PAM file with the top row first. */
static int write_pam(const char *path, int w, int h, const GLubyte *rgba)
{
    FILE *f = fopen(path, "wb");
    int y;
    if (!f) {
        perror(path);
        return 0;
    }
    fprintf(f, "P7\nWIDTH %d\nHEIGHT %d\nDEPTH 4\nMAXVAL 255\nTUPLTYPE RGB_ALPHA\nENDHDR\n", w, h);
    for (y = h - 1; y >= 0; y--)
        fwrite(rgba + (size_t)y * w * 4, 4, w, f);
    return fclose(f) == 0;
}

/* Finishes rendering and writes the context's buffer to argv[1]. */
static int end_test(void)
{
    GLenum err;
    int ok;
    glFinish();
    err = glGetError();
    if (err != GL_NO_ERROR) {
        fprintf(stderr, "GL error pending at the end: 0x%04x\n", err);
        return 3;
    }
    ok = write_pam(test_output, test_width, test_height, test_buffer);
    OSMesaDestroyContext(test_ctx);
    free(test_buffer);
    return ok ? 0 : 1;
}

/* Sets the viewport to cell (col, row) of a cols x rows grid over the buffer;
 * row 0 is the bottom row. */
static void panel(int col, int row, int cols, int rows)
{
    int w = test_width / cols, h = test_height / rows;
    glViewport(col * w, row * h, w, h);
}

/* An 8x8 RGBA checker (dark/light in red and green, blue ramping along s),
 * NEAREST filtered, under GL_MODULATE, in the bound 2D texture. */
static void modulated_checker_texture(void)
{
    GLubyte tex[8][8][4];
    int i, j;
    for (j = 0; j < 8; j++)
        for (i = 0; i < 8; i++) {
            GLubyte v = ((i ^ j) & 1) ? 224 : 48;
            tex[j][i][0] = v;
            tex[j][i][1] = (GLubyte)(255 - v);
            tex[j][i][2] = (GLubyte)(24 * i + 40);
            tex[j][i][3] = 255;
        }
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 8, 8, 0, GL_RGBA, GL_UNSIGNED_BYTE, tex);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE);
}

/* A 2D projection where one unit is one pixel of the current viewport. */
static void pixel_projection(int w, int h)
{
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(0, w, 0, h, -1, 1);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
}

/* ---- helpers for programs that print state ---- */

static const char *error_name(GLenum e)
{
    switch (e) {
    case GL_NO_ERROR: return "GL_NO_ERROR";
    case GL_INVALID_ENUM: return "GL_INVALID_ENUM";
    case GL_INVALID_VALUE: return "GL_INVALID_VALUE";
    case GL_INVALID_OPERATION: return "GL_INVALID_OPERATION";
    case GL_STACK_OVERFLOW: return "GL_STACK_OVERFLOW";
    case GL_STACK_UNDERFLOW: return "GL_STACK_UNDERFLOW";
    case GL_OUT_OF_MEMORY: return "GL_OUT_OF_MEMORY";
    default: {
        static char buf[32];
        sprintf(buf, "0x%04x", e);
        return buf;
    }
    }
}

/* Prints "what ERROR" for the pending error (and clears it). */
static void show_error(const char *what)
{
    printf("%s %s\n", what, error_name(glGetError()));
}

/* Prints a float with 6 significant digits; -0 prints as 0. */
static void print_float(double v)
{
    if (v == 0.0)
        v = 0.0;
    printf(" %.6g", v);
}

/* Prints a computed float rounded to 4 decimals, so that last-bit
 * differences between implementations of the same formula do not show. */
static void print_approx(double v)
{
    double r = floor(v * 10000.0 + 0.5) / 10000.0;
    if (r == 0.0)
        r = 0.0;
    printf(" %.4f", r);
}

/* Largest number of values a glGet query returns here (a matrix). */
#define MAX_GET 16
/* The value written by no query: shows how many values a query wrote. */
#define SENTINEL_I (-123456789)

/* Prints the n values of pname through glGetIntegerv, glGetFloatv,
 * glGetDoublev and glGetBooleanv, one line each, and any error raised. */
static void show_get(const char *name, GLenum pname, int n)
{
    GLint iv[MAX_GET];
    GLfloat fv[MAX_GET];
    GLdouble dv[MAX_GET];
    GLboolean bv[MAX_GET];
    int i;
    for (i = 0; i < MAX_GET; i++) {
        iv[i] = SENTINEL_I;
        bv[i] = 77;
    }
    glGetIntegerv(pname, iv);
    printf("%s.i", name);
    for (i = 0; i < n; i++)
        printf(" %d", iv[i]);
    printf("\n");
    glGetFloatv(pname, fv);
    printf("%s.f", name);
    for (i = 0; i < n; i++)
        print_float(fv[i]);
    printf("\n");
    glGetDoublev(pname, dv);
    printf("%s.d", name);
    for (i = 0; i < n; i++)
        print_float(dv[i]);
    printf("\n");
    glGetBooleanv(pname, bv);
    printf("%s.b", name);
    for (i = 0; i < n; i++)
        printf(" %d", bv[i]);
    printf("\n");
    {
        GLenum e = glGetError();
        if (e != GL_NO_ERROR)
            printf("%s.error %s\n", name, error_name(e));
    }
}

/* Like show_get for computed values (matrices): float and double rounded to
 * 4 decimals, no integer or boolean forms. */
static void show_get_approx(const char *name, GLenum pname, int n)
{
    GLfloat fv[MAX_GET];
    GLdouble dv[MAX_GET];
    int i;
    glGetFloatv(pname, fv);
    printf("%s.f", name);
    for (i = 0; i < n; i++)
        print_approx(fv[i]);
    printf("\n");
    glGetDoublev(pname, dv);
    printf("%s.d", name);
    for (i = 0; i < n; i++)
        print_approx(dv[i]);
    printf("\n");
    {
        GLenum e = glGetError();
        if (e != GL_NO_ERROR)
            printf("%s.error %s\n", name, error_name(e));
    }
}

/* Prints glIsEnabled(cap) and any error it raised. */
static void show_enabled(const char *name, GLenum cap)
{
    GLboolean b = glIsEnabled(cap);
    GLenum e = glGetError();
    printf("%s.enabled %d", name, b);
    if (e != GL_NO_ERROR)
        printf(" %s", error_name(e));
    printf("\n");
}

#define SHOW_GET(pname, n) show_get(#pname, pname, n)
#define SHOW_GET_APPROX(pname, n) show_get_approx(#pname, pname, n)
#define SHOW_ENABLED(cap) show_enabled(#cap, cap)

/* Ends a state program. */
static int end_state_test(void)
{
    GLenum e = glGetError();
    if (e != GL_NO_ERROR)
        printf("end.error %s\n", error_name(e));
    OSMesaDestroyContext(test_ctx);
    free(test_buffer);
    return 0;
}

#endif
