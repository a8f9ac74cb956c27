/* Misuse the tessellator must survive: null handles and pointers, NaN and
 * infinite coordinates, a large self-intersecting polygon, and callbacks
 * that call back into the same tessellator (ignored while it is busy) or
 * delete it. Prints a line per case; softgl only (SGI's GLU crashes on
 * some of these). */
#include <GL/gl.h>
#include <GL/glu.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>

#ifndef CALLBACK
#define CALLBACK
#endif
typedef void (CALLBACK *fp)(void);

static GLUtesselator *busy_tess;
static long vertices, errors, begins;
static GLdouble pool[20000][3];
static int used;

static void CALLBACK count_begin(GLenum m) { (void)m; begins++; }
static void CALLBACK count_vertex(void *d) { (void)d; vertices++; }
static void CALLBACK count_error(GLenum e) { (void)e; errors++; }
static void CALLBACK combine(GLdouble c[3], void *d[4], GLfloat w[4], void **out) {
    (void)d; (void)w;
    if (used < 20000) {
        pool[used][0] = c[0]; pool[used][1] = c[1]; pool[used][2] = c[2];
        *out = pool[used++];
    }
}
/* Calls into the tessellator that is running it. */
static void CALLBACK reenter_vertex(void *d) {
    GLdouble v[3] = {0, 0, 0};
    (void)d;
    vertices++;
    gluTessVertex(busy_tess, v, v);
    gluTessProperty(busy_tess, GLU_TESS_WINDING_RULE, GLU_TESS_WINDING_NONZERO);
    gluTessEndPolygon(busy_tess);
    gluDeleteTess(busy_tess);
}

static GLUtesselator *counting(void) {
    GLUtesselator *t = gluNewTess();
    gluTessCallback(t, GLU_TESS_BEGIN, (fp)count_begin);
    gluTessCallback(t, GLU_TESS_VERTEX, (fp)count_vertex);
    gluTessCallback(t, GLU_TESS_ERROR, (fp)count_error);
    gluTessCallback(t, GLU_TESS_COMBINE, (fp)combine);
    return t;
}

static void run(GLUtesselator *t, GLdouble (*v)[3], int n) {
    int i;
    gluTessBeginPolygon(t, NULL);
    gluTessBeginContour(t);
    for (i = 0; i < n; i++) gluTessVertex(t, v[i], v[i]);
    gluTessEndContour(t);
    gluTessEndPolygon(t);
}

int main(void) {
    static GLdouble v[5000][3];
    GLdouble d;
    GLUtesselator *t;
    int i;
    unsigned seed = 1;

    /* Null handles and pointers. */
    gluTessBeginPolygon(NULL, NULL);
    gluTessVertex(NULL, v[0], NULL);
    gluTessProperty(NULL, GLU_TESS_TOLERANCE, 0.5);
    gluGetTessProperty(NULL, GLU_TESS_TOLERANCE, &d);
    gluTessCallback(NULL, GLU_TESS_BEGIN, NULL);
    gluTessEndPolygon(NULL);
    gluDeleteTess(NULL);
    t = counting();
    gluTessBeginPolygon(t, NULL);
    gluTessBeginContour(t);
    gluTessVertex(t, NULL, NULL);
    gluTessEndContour(t);
    gluTessEndPolygon(t);
    gluGetTessProperty(t, GLU_TESS_TOLERANCE, NULL);
    printf("nulls ok\n");

    /* NaN and infinite coordinates. */
    for (i = 0; i < 6; i++) { v[i][0] = i % 3; v[i][1] = i / 3; v[i][2] = 0; }
    v[2][0] = NAN; v[4][1] = INFINITY; v[5][0] = -INFINITY;
    errors = 0;
    run(t, v, 6);
    printf("nan and infinity: errors %s\n", errors > 0 ? "reported" : "missing");

    /* A large random polygon: thousands of intersections. */
    for (i = 0; i < 5000; i++) {
        seed = seed * 1103515245u + 12345u; v[i][0] = (seed >> 8) % 1000;
        seed = seed * 1103515245u + 12345u; v[i][1] = (seed >> 8) % 1000;
        v[i][2] = 0;
    }
    vertices = 0;
    run(t, v, 300);
    printf("random 300: %s\n", vertices > 0 ? "drawn" : "empty");
    used = 20000; /* the combine callback now gives no vertex */
    errors = 0;
    run(t, v, 1000);
    printf("random 1000 without combined vertices: errors %s\n", errors > 0 ? "reported" : "missing");
    gluDeleteTess(t);

    /* Re-entry from a callback, and deletion from a callback. */
    busy_tess = counting();
    gluTessCallback(busy_tess, GLU_TESS_VERTEX, (fp)reenter_vertex);
    for (i = 0; i < 4; i++) { v[i][0] = i == 1 || i == 2; v[i][1] = i >= 2; v[i][2] = 0; }
    vertices = 0;
    run(busy_tess, v, 4);
    run(busy_tess, v, 4);
    printf("re-entry: %ld vertices\n", vertices);
    gluDeleteTess(busy_tess);
    gluTessEndPolygon(busy_tess); /* deleted: ignored */
    printf("done\n");
    return 0;
}
