/*
 * feedback.h - printing a feedback buffer or a selection buffer, for the
 * programs of c_tests/select/ (their output is compared with Mesa's).
 */
#ifndef SOFTGL_C_TESTS_FEEDBACK_H
#define SOFTGL_C_TESTS_FEEDBACK_H

#include "../common.h"

/* Pass-through markers put before line primitives: the stipple restarts at
 * every segment of GL_LINES and at the first of a strip or loop, which the
 * GL reports as GL_LINE_RESET_TOKEN (Mesa 22.3 reports GL_LINE_TOKEN; the
 * test that compares the outputs knows these markers). */
#define LINES_FOLLOW 100.0f
#define LINE_STRIP_FOLLOWS 101.0f

/* Values per vertex of each feedback type (RGBA mode). */
static int feedback_vertex_size(GLenum type)
{
    switch (type) {
    case GL_2D: return 2;
    case GL_3D: return 3;
    case GL_3D_COLOR: return 7;
    case GL_3D_COLOR_TEXTURE: return 11;
    case GL_4D_COLOR_TEXTURE: return 12;
    default: return 0;
    }
}

/* Prints the `count` values of a feedback buffer of `type`, one token or
 * vertex a line (values with 4 decimals). A negative count (overflow)
 * prints the whole buffer of `size` values. */
static void show_feedback(const char *what, const GLfloat *buf, GLint count, GLint size, GLenum type)
{
    GLint i = 0, end = count < 0 ? size : count;
    int per = feedback_vertex_size(type);
    printf("%s.count %d\n", what, count);
    while (i < end) {
        int token = (int)buf[i++], n = 0, k, j;
        switch (token) {
        case GL_POINT_TOKEN: printf("%s POINT\n", what); n = 1; break;
        case GL_LINE_TOKEN: printf("%s LINE\n", what); n = 2; break;
        case GL_LINE_RESET_TOKEN: printf("%s LINE_RESET\n", what); n = 2; break;
        case GL_BITMAP_TOKEN: printf("%s BITMAP\n", what); n = 1; break;
        case GL_DRAW_PIXEL_TOKEN: printf("%s DRAW_PIXEL\n", what); n = 1; break;
        case GL_COPY_PIXEL_TOKEN: printf("%s COPY_PIXEL\n", what); n = 1; break;
        case GL_POLYGON_TOKEN:
            if (i >= end) { printf("%s POLYGON (cut)\n", what); return; }
            n = (int)buf[i++];
            printf("%s POLYGON %d\n", what, n);
            break;
        case GL_PASS_THROUGH_TOKEN:
            if (i >= end) { printf("%s PASS_THROUGH (cut)\n", what); return; }
            printf("%s PASS_THROUGH %g\n", what, buf[i++]);
            continue;
        default:
            printf("%s unknown token %g\n", what, buf[i - 1]);
            return;
        }
        for (k = 0; k < n; k++) {
            printf("%s  ", what);
            for (j = 0; j < per; j++) {
                if (i >= end) { printf(" (cut)\n"); return; }
                print_approx(buf[i++]);
            }
            printf("\n");
        }
    }
}

/* Prints the hit records of a selection buffer: the hit count glRenderMode
 * returned, then one line per record. */
static void show_hits(const char *what, const GLuint *buf, GLint hits, GLint size)
{
    GLint h, k = 0;
    printf("%s.hits %d\n", what, hits);
    for (h = 0; h < hits; h++) {
        GLuint n, j;
        if (k + 3 > size) { printf("%s (cut)\n", what); return; }
        n = buf[k];
        printf("%s names %u z %u %u :", what, n, buf[k + 1], buf[k + 2]);
        for (j = 0; j < n && k + 3 + (GLint)j < size; j++)
            printf(" %u", buf[k + 3 + j]);
        printf("\n");
        k += 3 + n;
    }
}

#endif
