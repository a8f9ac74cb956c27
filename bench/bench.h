/*
 * bench.h - the frame loop shared by softgl's benchmark programs.
 *
 * Each benchmark is an OSMesa program (no GLUT, no window): it makes an RGBA
 * context with a 24-bit depth buffer on a buffer of its scene's size, calls
 * the scene's setup once (not timed), then draws N frames, timing each with
 * clock_gettime(CLOCK_MONOTONIC) around the drawing (from glClear) and
 * glFinish, and the CPU time the process spent meanwhile. It prints:
 *
 *     # scene NAME WxH              what was drawn
 *     # renderer STRING             glGetString(GL_RENDERER)
 *     # KEY VALUE ...               whatever the scene reports (e.g. triangles)
 *     frame 1 12.345 11.902         one line per frame: its number, then ms of
 *                                   wall time and of CPU time (CLOCK_PROCESS_
 *                                   CPUTIME_ID: every thread of the process)
 *
 * usage: PROGRAM [-f FRAMES] [-o OUT.pam] [scene switch]
 *   -f FRAMES   how many frames (default: the scene's)
 *   -o OUT.pam  write the last frame as PAM (RGB_ALPHA, top row first)
 *   a scene may have one switch of its own (gears: -l, display lists)
 *
 * Exit status 0; 1 when the context cannot be made, 2 for bad usage, 3 when
 * a GL error is pending at the end (the scene relied on a rejected call).
 */
#ifndef SOFTGL_BENCH_H
#define SOFTGL_BENCH_H

#include <GL/osmesa.h>
#include <GL/gl.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#ifndef M_PI
#define M_PI 3.14159265358979323846
#endif

struct scene {
    const char *name;
    int width, height;
    int frames;                  /* default frame count */
    void (*setup)(void);         /* once, untimed; may print "# key value" */
    void (*draw)(int frame);     /* one frame, from glClear on; frame counts from 0 */
    const char *option;          /* a switch of the scene's own (e.g. "-l"), or NULL */
};

/* set when the scene's own switch was given */
static int bench_option;

static double bench_ms(clockid_t clock)
{
    struct timespec t;
    clock_gettime(clock, &t);
    return t.tv_sec * 1e3 + t.tv_nsec / 1e6;
}

static int bench_write_pam(const char *path, int w, int h, const GLubyte *rgba)
{
    FILE *f = fopen(path, "wb");
    int y;
    if (!f)
        return 0;
    fprintf(f, "P7\nWIDTH %d\nHEIGHT %d\nDEPTH 4\nMAXVAL 255\nTUPLTYPE RGB_ALPHA\nENDHDR\n", w, h);
    for (y = h - 1; y >= 0; y--)
        fwrite(rgba + (size_t)y * w * 4, 4, (size_t)w, f);
    return fclose(f) == 0;
}

static int bench_run(const struct scene *s, int argc, char **argv)
{
    int frames = s->frames, i;
    const char *out = NULL;
    OSMesaContext ctx;
    GLubyte *buffer;
    GLenum err;

    for (i = 1; i < argc; i++) {
        if (!strcmp(argv[i], "-f") && i + 1 < argc)
            frames = atoi(argv[++i]);
        else if (!strcmp(argv[i], "-o") && i + 1 < argc)
            out = argv[++i];
        else if (s->option && !strcmp(argv[i], s->option))
            bench_option = 1;
        else {
            fprintf(stderr, "usage: %s [-f FRAMES] [-o OUT.pam]%s%s\n", argv[0], s->option ? " " : "",
                    s->option ? s->option : "");
            return 2;
        }
    }
    if (frames < 1) {
        fprintf(stderr, "%s: -f needs a positive frame count\n", argv[0]);
        return 2;
    }
    ctx = OSMesaCreateContextExt(OSMESA_RGBA, 24, 0, 0, NULL);
    buffer = calloc((size_t)s->width * s->height, 4);
    if (!ctx || !buffer || !OSMesaMakeCurrent(ctx, buffer, GL_UNSIGNED_BYTE, s->width, s->height)) {
        fprintf(stderr, "%s: cannot make an OSMesa context of %dx%d\n", argv[0], s->width, s->height);
        return 1;
    }
    printf("# scene %s %dx%d\n", s->name, s->width, s->height);
    printf("# renderer %s\n", (const char *)glGetString(GL_RENDERER));
    s->setup();
    for (i = 0; i < frames; i++) {
        double t0 = bench_ms(CLOCK_MONOTONIC), c0 = bench_ms(CLOCK_PROCESS_CPUTIME_ID), t1, c1;
        s->draw(i);
        glFinish();
        t1 = bench_ms(CLOCK_MONOTONIC);
        c1 = bench_ms(CLOCK_PROCESS_CPUTIME_ID);
        printf("frame %d %.3f %.3f\n", i + 1, t1 - t0, c1 - c0);
    }
    err = glGetError();
    if (err != GL_NO_ERROR) {
        fprintf(stderr, "%s: GL error 0x%04x pending after the last frame\n", argv[0], err);
        return 3;
    }
    if (out && !bench_write_pam(out, s->width, s->height, buffer)) {
        fprintf(stderr, "%s: cannot write %s\n", argv[0], out);
        return 1;
    }
    OSMesaDestroyContext(ctx);
    free(buffer);
    return 0;
}

#endif
