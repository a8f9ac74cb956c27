/*
 * extremes.h - set-up shared by the numerical-extremes programs.
 *
 * Each program makes one OSMesa context (RGBA, 24-bit depth) on a small
 * buffer and prints "name value..." lines that tests/extremes.rs compares
 * with the analytic expectation and with Mesa's output.
 */
#ifndef SOFTGL_EXTREMES_H
#define SOFTGL_EXTREMES_H

#include <GL/osmesa.h>
#include <GL/gl.h>
#include <GL/glu.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

static OSMesaContext ex_ctx;
static GLubyte *ex_buf;
static int ex_w, ex_h;

static void ex_begin(int w, int h)
{
    ex_ctx = OSMesaCreateContextExt(OSMESA_RGBA, 24, 0, 0, NULL);
    ex_w = w;
    ex_h = h;
    ex_buf = calloc((size_t)w * h, 4);
    if (!ex_ctx || !ex_buf || !OSMesaMakeCurrent(ex_ctx, ex_buf, GL_UNSIGNED_BYTE, w, h)) {
        fprintf(stderr, "no context\n");
        exit(1);
    }
}

static int ex_end(void)
{
    GLenum e = glGetError();
    OSMesaDestroyContext(ex_ctx);
    free(ex_buf);
    if (e != GL_NO_ERROR) {
        fprintf(stderr, "GL error pending at the end: 0x%04x\n", e);
        return 3;
    }
    return 0;
}

/* The pixel (x, y) (y up) after glFinish. */
static const GLubyte *ex_pixel(int x, int y)
{
    glFinish();
    return ex_buf + ((size_t)y * ex_w + x) * 4;
}

/* Pixels whose colour is not (r, g, b). */
static int ex_count_not(int r, int g, int b)
{
    int n = 0, i;
    glFinish();
    for (i = 0; i < ex_w * ex_h; i++) {
        const GLubyte *p = ex_buf + (size_t)i * 4;
        if (p[0] != r || p[1] != g || p[2] != b)
            n++;
    }
    return n;
}

static void ex_identity(void)
{
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
}

#endif
