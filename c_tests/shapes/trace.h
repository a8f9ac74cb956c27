/*
 * trace.h - records the geometry a program sends to the GL, so that two
 * implementations of GLU or GLUT can be compared vertex by vertex.
 *
 * Include it in exactly one C file of a program and link with -rdynamic
 * (and -ldl). It defines the GL entry points below; because the executable
 * comes first in the symbol scope, they see every call made by the program
 * and by the libraries it uses (libGLU, libglut, or softgl's GLU/GLUT, which
 * look their GL functions up by name), record it, and pass it on to the real
 * GL (dlsym RTLD_NEXT).
 *
 * The record is one line per event, independent of how the geometry was
 * sent (immediate mode or vertex arrays):
 *     begin TRIANGLE_STRIP
 *     v X Y Z W n NX NY NZ t S T    (a vertex with the normal and texture
 *     end                             coordinates current for it)
 *     bitmap W H XORIG YORIG XMOVE YMOVE HEXBYTES
 *     translate X Y Z   raster X Y Z W   window X Y Z
 * Numbers are printed with 9 significant digits, which identifies a float
 * exactly. Only calls between trace_section() and trace_stop() are written.
 */
#ifndef SOFTGL_TRACE_H
#define SOFTGL_TRACE_H

#ifndef _GNU_SOURCE
#define _GNU_SOURCE
#endif
#include <dlfcn.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <GL/gl.h>

static FILE *trace_out;
static int trace_on;
static GLfloat trace_normal[3] = {0, 0, 1};
static GLfloat trace_tex[2] = {0, 0};

/* Client arrays, as glVertexPointer & co. set them (float arrays only). */
struct trace_array {
    int enabled, size;
    GLenum type;
    GLsizei stride;
    const void *ptr;
};
static struct trace_array trace_va, trace_na, trace_ta;

/* The unpack state glBitmap reads (row length and alignment). */
static GLint trace_row_length, trace_alignment = 4, trace_lsb_first;
static GLint trace_saved_row_length, trace_saved_alignment = 4, trace_saved_lsb_first;

/* Opens the record file (from $TRACE_OUT, else the given path). */
static void trace_open(const char *path)
{
    const char *env = getenv("TRACE_OUT");
    trace_out = fopen(env ? env : path, "w");
    if (!trace_out) {
        perror("trace_open");
        exit(2);
    }
}

/* Starts recording under a heading. */
static void trace_section(const char *name)
{
    if (trace_out) {
        fprintf(trace_out, "== %s\n", name);
        trace_on = 1;
    }
}

static void trace_stop(void)
{
    trace_on = 0;
    if (trace_out)
        fflush(trace_out);
}

static void trace_note(const char *text)
{
    if (trace_out) {
        fprintf(trace_out, "note %s\n", text);
        fflush(trace_out);
    }
}

static void trace_close(void)
{
    if (trace_out) {
        fclose(trace_out);
        trace_out = NULL;
    }
}

static void *trace_next(const char *name)
{
    void *p = dlsym(RTLD_NEXT, name);
    if (!p) {
        fprintf(stderr, "trace: no %s in the GL\n", name);
        exit(2);
    }
    return p;
}

/* `real`: the GL's own function of that name. */
#define TRACE_NEXT(name)                                                                                               \
    static __typeof__(name) *real;                                                                                     \
    if (!real)                                                                                                         \
    real = (__typeof__(name) *)trace_next(#name)

static const char *trace_mode_name(GLenum mode)
{
    switch (mode) {
    case GL_POINTS: return "POINTS";
    case GL_LINES: return "LINES";
    case GL_LINE_LOOP: return "LINE_LOOP";
    case GL_LINE_STRIP: return "LINE_STRIP";
    case GL_TRIANGLES: return "TRIANGLES";
    case GL_TRIANGLE_STRIP: return "TRIANGLE_STRIP";
    case GL_TRIANGLE_FAN: return "TRIANGLE_FAN";
    case GL_QUADS: return "QUADS";
    case GL_QUAD_STRIP: return "QUAD_STRIP";
    case GL_POLYGON: return "POLYGON";
    default: return "?";
    }
}

static void trace_vertex_record(GLfloat x, GLfloat y, GLfloat z, GLfloat w)
{
    if (trace_on)
        fprintf(trace_out, "v %.9g %.9g %.9g %.9g n %.9g %.9g %.9g t %.9g %.9g\n", x, y, z, w, trace_normal[0],
                trace_normal[1], trace_normal[2], trace_tex[0], trace_tex[1]);
}

/* ---- immediate mode ---- */

void glBegin(GLenum mode)
{
    TRACE_NEXT(glBegin);
    if (trace_on)
        fprintf(trace_out, "begin %s\n", trace_mode_name(mode));
    real(mode);
}

void glEnd(void)
{
    TRACE_NEXT(glEnd);
    if (trace_on)
        fprintf(trace_out, "end\n");
    real();
}

void glNormal3f(GLfloat x, GLfloat y, GLfloat z)
{
    TRACE_NEXT(glNormal3f);
    trace_normal[0] = x, trace_normal[1] = y, trace_normal[2] = z;
    real(x, y, z);
}

void glNormal3fv(const GLfloat *v)
{
    TRACE_NEXT(glNormal3fv);
    memcpy(trace_normal, v, sizeof trace_normal);
    real(v);
}

void glNormal3d(GLdouble x, GLdouble y, GLdouble z)
{
    TRACE_NEXT(glNormal3d);
    trace_normal[0] = (GLfloat)x, trace_normal[1] = (GLfloat)y, trace_normal[2] = (GLfloat)z;
    real(x, y, z);
}

void glTexCoord2f(GLfloat s, GLfloat t)
{
    TRACE_NEXT(glTexCoord2f);
    trace_tex[0] = s, trace_tex[1] = t;
    real(s, t);
}

void glTexCoord2fv(const GLfloat *v)
{
    TRACE_NEXT(glTexCoord2fv);
    trace_tex[0] = v[0], trace_tex[1] = v[1];
    real(v);
}

void glTexCoord4f(GLfloat s, GLfloat t, GLfloat r, GLfloat q)
{
    TRACE_NEXT(glTexCoord4f);
    trace_tex[0] = s, trace_tex[1] = t;
    real(s, t, r, q);
}

void glVertex2f(GLfloat x, GLfloat y)
{
    TRACE_NEXT(glVertex2f);
    trace_vertex_record(x, y, 0, 1);
    real(x, y);
}

void glVertex3f(GLfloat x, GLfloat y, GLfloat z)
{
    TRACE_NEXT(glVertex3f);
    trace_vertex_record(x, y, z, 1);
    real(x, y, z);
}

void glVertex3fv(const GLfloat *v)
{
    TRACE_NEXT(glVertex3fv);
    trace_vertex_record(v[0], v[1], v[2], 1);
    real(v);
}

void glVertex3d(GLdouble x, GLdouble y, GLdouble z)
{
    TRACE_NEXT(glVertex3d);
    trace_vertex_record((GLfloat)x, (GLfloat)y, (GLfloat)z, 1);
    real(x, y, z);
}

/* ---- vertex arrays ---- */

static struct trace_array *trace_array_for(GLenum cap)
{
    switch (cap) {
    case GL_VERTEX_ARRAY: return &trace_va;
    case GL_NORMAL_ARRAY: return &trace_na;
    case GL_TEXTURE_COORD_ARRAY: return &trace_ta;
    default: return NULL;
    }
}

void glEnableClientState(GLenum cap)
{
    TRACE_NEXT(glEnableClientState);
    struct trace_array *a = trace_array_for(cap);
    if (a)
        a->enabled = 1;
    real(cap);
}

void glDisableClientState(GLenum cap)
{
    TRACE_NEXT(glDisableClientState);
    struct trace_array *a = trace_array_for(cap);
    if (a)
        a->enabled = 0;
    real(cap);
}

void glVertexPointer(GLint size, GLenum type, GLsizei stride, const void *ptr)
{
    TRACE_NEXT(glVertexPointer);
    trace_va.size = size, trace_va.type = type, trace_va.stride = stride, trace_va.ptr = ptr;
    real(size, type, stride, ptr);
}

void glNormalPointer(GLenum type, GLsizei stride, const void *ptr)
{
    TRACE_NEXT(glNormalPointer);
    trace_na.size = 3, trace_na.type = type, trace_na.stride = stride, trace_na.ptr = ptr;
    real(type, stride, ptr);
}

void glTexCoordPointer(GLint size, GLenum type, GLsizei stride, const void *ptr)
{
    TRACE_NEXT(glTexCoordPointer);
    trace_ta.size = size, trace_ta.type = type, trace_ta.stride = stride, trace_ta.ptr = ptr;
    real(size, type, stride, ptr);
}

static const GLfloat *trace_element(const struct trace_array *a, int i)
{
    int stride = a->stride ? a->stride : a->size * (int)sizeof(GLfloat);
    if (a->type != GL_FLOAT) {
        fprintf(stderr, "trace: only float arrays are recorded\n");
        exit(2);
    }
    return (const GLfloat *)((const char *)a->ptr + (size_t)i * stride);
}

/* One array element, as glArrayElement would send it. Arrays do not change
 * the recorded current values (Mesa leaves them as they were). */
static void trace_array_element(int i)
{
    GLfloat n[3], t[2];
    memcpy(n, trace_normal, sizeof n);
    memcpy(t, trace_tex, sizeof t);
    if (trace_na.enabled)
        memcpy(trace_normal, trace_element(&trace_na, i), sizeof n);
    if (trace_ta.enabled)
        memcpy(trace_tex, trace_element(&trace_ta, i), sizeof t);
    if (trace_va.enabled) {
        const GLfloat *v = trace_element(&trace_va, i);
        trace_vertex_record(v[0], v[1], trace_va.size > 2 ? v[2] : 0, trace_va.size > 3 ? v[3] : 1);
    }
    memcpy(trace_normal, n, sizeof n);
    memcpy(trace_tex, t, sizeof t);
}

void glDrawArrays(GLenum mode, GLint first, GLsizei count)
{
    TRACE_NEXT(glDrawArrays);
    if (trace_on) {
        int i;
        fprintf(trace_out, "begin %s\n", trace_mode_name(mode));
        for (i = 0; i < count; i++)
            trace_array_element(first + i);
        fprintf(trace_out, "end\n");
    }
    real(mode, first, count);
}

void glDrawElements(GLenum mode, GLsizei count, GLenum type, const void *indices)
{
    TRACE_NEXT(glDrawElements);
    if (trace_on) {
        int i;
        fprintf(trace_out, "begin %s\n", trace_mode_name(mode));
        for (i = 0; i < count; i++) {
            int idx = type == GL_UNSIGNED_SHORT  ? ((const GLushort *)indices)[i]
                      : type == GL_UNSIGNED_INT ? (int)((const GLuint *)indices)[i]
                                                : ((const GLubyte *)indices)[i];
            trace_array_element(idx);
        }
        fprintf(trace_out, "end\n");
    }
    real(mode, count, type, indices);
}

/* ---- transforms and raster positions ---- */

void glTranslatef(GLfloat x, GLfloat y, GLfloat z)
{
    TRACE_NEXT(glTranslatef);
    if (trace_on)
        fprintf(trace_out, "translate %.9g %.9g %.9g\n", x, y, z);
    real(x, y, z);
}

void glRasterPos2i(GLint x, GLint y)
{
    TRACE_NEXT(glRasterPos2i);
    if (trace_on)
        fprintf(trace_out, "raster %d %d 0 1\n", x, y);
    real(x, y);
}

void glRasterPos2f(GLfloat x, GLfloat y)
{
    TRACE_NEXT(glRasterPos2f);
    if (trace_on)
        fprintf(trace_out, "raster %.9g %.9g 0 1\n", x, y);
    real(x, y);
}

/* ---- bitmaps ---- */

void glPixelStorei(GLenum pname, GLint param)
{
    TRACE_NEXT(glPixelStorei);
    if (pname == GL_UNPACK_ROW_LENGTH)
        trace_row_length = param;
    else if (pname == GL_UNPACK_ALIGNMENT)
        trace_alignment = param;
    else if (pname == GL_UNPACK_LSB_FIRST)
        trace_lsb_first = param;
    real(pname, param);
}

void glPushClientAttrib(GLbitfield mask)
{
    TRACE_NEXT(glPushClientAttrib);
    trace_saved_row_length = trace_row_length;
    trace_saved_alignment = trace_alignment;
    trace_saved_lsb_first = trace_lsb_first;
    real(mask);
}

void glPopClientAttrib(void)
{
    TRACE_NEXT(glPopClientAttrib);
    trace_row_length = trace_saved_row_length;
    trace_alignment = trace_saved_alignment;
    trace_lsb_first = trace_saved_lsb_first;
    real();
}

void glBitmap(GLsizei w, GLsizei h, GLfloat xorig, GLfloat yorig, GLfloat xmove, GLfloat ymove, const GLubyte *bits)
{
    TRACE_NEXT(glBitmap);
    if (trace_on) {
        int row = trace_row_length > 0 ? trace_row_length : w;
        int bytes = (row + 7) / 8;
        int a = trace_alignment > 0 ? trace_alignment : 1;
        int stride = (bytes + a - 1) / a * a;
        int r, c;
        fprintf(trace_out, "bitmap %d %d %.9g %.9g %.9g %.9g ", w, h, xorig, yorig, xmove, ymove);
        /* The bits of each row that the bitmap uses, most significant first. */
        for (r = 0; bits && r < h; r++) {
            for (c = 0; c < (w + 7) / 8; c++)
                fprintf(trace_out, "%02x", bits[r * stride + c]);
            fputc(r + 1 < h ? '.' : ' ', trace_out);
        }
        fprintf(trace_out, "%s\n", trace_lsb_first ? "lsb" : "msb");
    }
    real(w, h, xorig, yorig, xmove, ymove, bits);
}

#endif
