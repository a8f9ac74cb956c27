/* Prints every tessellator callback for a set of polygons: convex and
 * concave, stars under each winding rule, holes, self-intersections with
 * and without a combine callback, degenerate and duplicate vertices,
 * boundary-only output, edge flags, the _DATA callbacks, the GLU 1.0
 * interface and the error cases. The same program is built against SGI's
 * GLU (the system's) and softgl's; the traces must be identical. */
#include <GL/gl.h>
#include <GL/glu.h>
#include <stdio.h>
#include <string.h>
#include <math.h>

#ifndef CALLBACK
#define CALLBACK
#endif

static GLdouble V[8192][3];
static int nv;
static GLdouble C[8192][3];
static int nc;
static int polygon_tag = 7;

static void name(const void *p, char *out) {
    const GLdouble *d = (const GLdouble *)p;
    if (p == NULL) strcpy(out, "null");
    else if (d >= &V[0][0] && d < &V[nv][0]) sprintf(out, "%d", (int)((d - &V[0][0]) / 3));
    else if (d >= &C[0][0] && d < &C[nc][0]) sprintf(out, "c%d", (int)((d - &C[0][0]) / 3));
    else strcpy(out, "?");
}

static const char *mode_name(GLenum m) {
    switch (m) {
    case GL_TRIANGLES: return "TRIANGLES";
    case GL_TRIANGLE_FAN: return "TRIANGLE_FAN";
    case GL_TRIANGLE_STRIP: return "TRIANGLE_STRIP";
    case GL_LINE_LOOP: return "LINE_LOOP";
    default: return "?";
    }
}

static void CALLBACK cb_begin(GLenum m) { printf("  begin %s\n", mode_name(m)); }
static void CALLBACK cb_end(void) { printf("  end\n"); }
static void CALLBACK cb_vertex(void *d) { char n[32]; name(d, n); printf("    v %s\n", n); }
static void CALLBACK cb_edge(GLboolean f) { printf("    edge %d\n", f); }
static void CALLBACK cb_error(GLenum e) { printf("  error %u\n", e); }
static void CALLBACK cb_combine(GLdouble c[3], void *d[4], GLfloat w[4], void **out) {
    char n[4][32];
    int i;
    for (i = 0; i < 4; i++) name(d[i], n[i]);
    C[nc][0] = c[0]; C[nc][1] = c[1]; C[nc][2] = c[2];
    printf("  combine c%d = (%.17g %.17g %.17g) from %s %s %s %s w %.9g %.9g %.9g %.9g\n", nc,
           c[0], c[1], c[2], n[0], n[1], n[2], n[3], w[0], w[1], w[2], w[3]);
    *out = C[nc];
    nc++;
}

static void tag(void *p) { if (p != &polygon_tag) printf("  (wrong polygon data)\n"); }
static void CALLBACK cbd_begin(GLenum m, void *p) { tag(p); printf("  begin_data %s\n", mode_name(m)); }
static void CALLBACK cbd_end(void *p) { tag(p); printf("  end_data\n"); }
static void CALLBACK cbd_vertex(void *d, void *p) { char n[32]; tag(p); name(d, n); printf("    vd %s\n", n); }
static void CALLBACK cbd_edge(GLboolean f, void *p) { tag(p); printf("    edge_data %d\n", f); }
static void CALLBACK cbd_error(GLenum e, void *p) { printf("  error_data %u%s\n", e, p == &polygon_tag ? "" : " (no data)"); }
static void CALLBACK cbd_combine(GLdouble c[3], void *d[4], GLfloat w[4], void **out, void *p) {
    tag(p);
    printf("  combine_data:");
    cb_combine(c, d, w, out);
}

typedef void (CALLBACK *fp)(void);

static GLUtesselator *standard(int edge_flags, int combine) {
    GLUtesselator *t = gluNewTess();
    gluTessCallback(t, GLU_TESS_BEGIN, (fp)cb_begin);
    gluTessCallback(t, GLU_TESS_END, (fp)cb_end);
    gluTessCallback(t, GLU_TESS_VERTEX, (fp)cb_vertex);
    gluTessCallback(t, GLU_TESS_ERROR, (fp)cb_error);
    if (edge_flags) gluTessCallback(t, GLU_TESS_EDGE_FLAG, (fp)cb_edge);
    if (combine) gluTessCallback(t, GLU_TESS_COMBINE, (fp)cb_combine);
    return t;
}

/* Adds a vertex to the table and to the contour being built. */
static void vtx(GLUtesselator *t, double x, double y, double z) {
    V[nv][0] = x; V[nv][1] = y; V[nv][2] = z;
    gluTessVertex(t, V[nv], V[nv]);
    nv++;
}

static void contour(GLUtesselator *t, const double *xy, int n) {
    int i;
    gluTessBeginContour(t);
    for (i = 0; i < n; i++) vtx(t, xy[2 * i], xy[2 * i + 1], 0);
    gluTessEndContour(t);
}

/* One polygon of up to three contours (n2, n3 may be 0). */
static void polygon(const char *title, GLUtesselator *t, const double *a, int na,
                    const double *b, int nb, const double *c, int ncount) {
    printf("%s\n", title);
    nv = 0;
    nc = 0;
    gluTessBeginPolygon(t, NULL);
    contour(t, a, na);
    if (nb) contour(t, b, nb);
    if (ncount) contour(t, c, ncount);
    gluTessEndPolygon(t);
}

static const GLenum rules[5] = {GLU_TESS_WINDING_ODD, GLU_TESS_WINDING_NONZERO, GLU_TESS_WINDING_POSITIVE,
                                GLU_TESS_WINDING_NEGATIVE, GLU_TESS_WINDING_ABS_GEQ_TWO};
static const char *rule_names[5] = {"odd", "nonzero", "positive", "negative", "abs_geq_two"};

/* A deterministic pseudo-random sequence, the same on every system. */
static unsigned lcg = 12345u;
static double rnd(void) {
    lcg = lcg * 1103515245u + 12345u;
    return (double)((lcg >> 8) & 0xffff) / 65536.0;
}

int main(void) {
    static const double square[] = {0, 0, 4, 0, 4, 4, 0, 4};
    static const double square_cw[] = {0, 0, 0, 4, 4, 4, 4, 0};
    static const double hole[] = {1, 1, 1, 3, 3, 3, 3, 1};
    static const double hole_ccw[] = {1, 1, 3, 1, 3, 3, 1, 3};
    static const double tri[] = {0, 0, 3, 0, 1, 2};
    static const double concave[] = {0, 0, 6, 0, 6, 4, 3, 1, 0, 4};
    static const double arrow[] = {0, 2, 3, 0, 6, 2, 3, 1};
    static const double comb[] = {0, 0, 8, 0, 8, 3, 7, 3, 7, 1, 6, 1, 6, 3, 5, 3, 5, 1, 4, 1, 4, 3,
                                  3, 3, 3, 1, 2, 1, 2, 3, 1, 3, 1, 1, 0.5, 1, 0.5, 3, 0, 3};
    static const double star[] = {0, 3, 1.76, -2.43, -2.85, 0.93, 2.85, 0.93, -1.76, -2.43};
    static const double bowtie[] = {0, 0, 4, 4, 4, 0, 0, 4};
    static const double collinear[] = {0, 0, 1, 0, 2, 0, 3, 0, 3, 2, 0, 2};
    static const double duplicate[] = {0, 0, 2, 0, 2, 0, 2, 2, 0, 2, 0, 0};
    static const double two[] = {0, 0, 1, 1};
    static const double flat[] = {0, 0, 1, 1, 2, 2};
    static const double spike[] = {0, 0, 4, 0, 4, 2, 2, 2, 2, 5, 2, 2, 0, 2};
    static const double overlap[] = {2, 2, 6, 2, 6, 6, 2, 6};
    static const double touching[] = {4, 0, 8, 0, 8, 4, 4, 4};
    GLUtesselator *t;
    int r, i, k;
    GLdouble value;
    char title[128];

    /* Simple shapes with the plain callbacks. */
    t = standard(0, 1);
    polygon("triangle", t, tri, 3, 0, 0, 0, 0);
    polygon("square", t, square, 4, 0, 0, 0, 0);
    polygon("square clockwise", t, square_cw, 4, 0, 0, 0, 0);
    polygon("concave", t, concave, 5, 0, 0, 0, 0);
    polygon("arrow", t, arrow, 4, 0, 0, 0, 0);
    polygon("comb", t, comb, 20, 0, 0, 0, 0);
    polygon("square with hole", t, square, 4, hole, 4, 0, 0);
    polygon("square with same-direction hole", t, square, 4, hole_ccw, 4, 0, 0);
    polygon("bowtie", t, bowtie, 4, 0, 0, 0, 0);
    polygon("collinear", t, collinear, 6, 0, 0, 0, 0);
    polygon("duplicate vertices", t, duplicate, 6, 0, 0, 0, 0);
    polygon("two vertices", t, two, 2, 0, 0, 0, 0);
    polygon("zero area", t, flat, 3, 0, 0, 0, 0);
    polygon("spike", t, spike, 7, 0, 0, 0, 0);
    polygon("overlapping squares", t, square, 4, overlap, 4, 0, 0);
    polygon("touching squares", t, square, 4, touching, 4, 0, 0);
    polygon("three contours", t, square, 4, hole, 4, overlap, 4);
    for (r = 0; r < 5; r++) {
        gluTessProperty(t, GLU_TESS_WINDING_RULE, rules[r]);
        sprintf(title, "star %s", rule_names[r]);
        polygon(title, t, star, 5, 0, 0, 0, 0);
        sprintf(title, "overlap %s", rule_names[r]);
        polygon(title, t, square, 4, overlap, 4, 0, 0);
        sprintf(title, "same-direction hole %s", rule_names[r]);
        polygon(title, t, square, 4, hole_ccw, 4, 0, 0);
        sprintf(title, "clockwise square %s", rule_names[r]);
        polygon(title, t, square_cw, 4, 0, 0, 0, 0);
    }
    gluTessProperty(t, GLU_TESS_WINDING_RULE, GLU_TESS_WINDING_ODD);

    /* Boundary only. */
    gluTessProperty(t, GLU_TESS_BOUNDARY_ONLY, GL_TRUE);
    polygon("boundary square", t, square, 4, 0, 0, 0, 0);
    polygon("boundary hole", t, square, 4, hole, 4, 0, 0);
    polygon("boundary star", t, star, 5, 0, 0, 0, 0);
    polygon("boundary overlap", t, square, 4, overlap, 4, 0, 0);
    gluTessProperty(t, GLU_TESS_WINDING_RULE, GLU_TESS_WINDING_NONZERO);
    polygon("boundary star nonzero", t, star, 5, 0, 0, 0, 0);
    gluTessProperty(t, GLU_TESS_BOUNDARY_ONLY, GL_FALSE);
    gluTessProperty(t, GLU_TESS_WINDING_RULE, GLU_TESS_WINDING_ODD);

    /* A given normal, and polygons in other planes. */
    gluTessNormal(t, 0, 0, -1);
    polygon("square, normal -z", t, square, 4, 0, 0, 0, 0);
    polygon("concave, normal -z", t, concave, 5, 0, 0, 0, 0);
    gluTessNormal(t, 0, 0, 0);
    printf("xz plane\n");
    nv = nc = 0;
    gluTessBeginPolygon(t, NULL);
    gluTessBeginContour(t);
    vtx(t, 0, 0, 0); vtx(t, 4, 0, 0); vtx(t, 4, 0, 4); vtx(t, 2, 0, 1); vtx(t, 0, 0, 4);
    gluTessEndContour(t);
    gluTessEndPolygon(t);
    printf("tilted plane\n");
    nv = nc = 0;
    gluTessBeginPolygon(t, NULL);
    gluTessBeginContour(t);
    vtx(t, 0, 0, 0); vtx(t, 4, 1, 2); vtx(t, 4, 5, 3); vtx(t, 2, 2, 1.5); vtx(t, 0, 4, 1);
    gluTessEndContour(t);
    gluTessEndPolygon(t);
    gluDeleteTess(t);

    /* Edge flags: separate triangles, boundary edges flagged. */
    t = standard(1, 1);
    polygon("flags triangle", t, tri, 3, 0, 0, 0, 0);
    polygon("flags square", t, square, 4, 0, 0, 0, 0);
    polygon("flags concave", t, concave, 5, 0, 0, 0, 0);
    polygon("flags hole", t, square, 4, hole, 4, 0, 0);
    polygon("flags star", t, star, 5, 0, 0, 0, 0);
    polygon("flags comb", t, comb, 20, 0, 0, 0, 0);
    gluTessCallback(t, GLU_TESS_EDGE_FLAG, NULL);
    polygon("flags removed", t, concave, 5, 0, 0, 0, 0);
    gluDeleteTess(t);

    /* No combine callback: the intersection cannot be made. */
    t = standard(0, 0);
    polygon("bowtie without combine", t, bowtie, 4, 0, 0, 0, 0);
    polygon("star without combine", t, star, 5, 0, 0, 0, 0);
    polygon("duplicates without combine", t, duplicate, 6, 0, 0, 0, 0);
    gluDeleteTess(t);

    /* The _DATA callbacks, which take precedence over the plain ones. */
    t = standard(0, 1);
    gluTessCallback(t, GLU_TESS_BEGIN_DATA, (fp)cbd_begin);
    gluTessCallback(t, GLU_TESS_END_DATA, (fp)cbd_end);
    gluTessCallback(t, GLU_TESS_VERTEX_DATA, (fp)cbd_vertex);
    gluTessCallback(t, GLU_TESS_ERROR_DATA, (fp)cbd_error);
    gluTessCallback(t, GLU_TESS_COMBINE_DATA, (fp)cbd_combine);
    printf("data callbacks\n");
    nv = nc = 0;
    gluTessBeginPolygon(t, &polygon_tag);
    contour(t, star, 5);
    gluTessEndPolygon(t);
    printf("data callbacks, fast path\n");
    nv = nc = 0;
    gluTessBeginPolygon(t, &polygon_tag);
    contour(t, square, 4);
    gluTessEndPolygon(t);
    gluTessCallback(t, GLU_TESS_EDGE_FLAG_DATA, (fp)cbd_edge);
    printf("data callbacks with edge flags\n");
    nv = nc = 0;
    gluTessBeginPolygon(t, &polygon_tag);
    contour(t, concave, 5);
    gluTessEndPolygon(t);
    printf("data errors\n");
    gluTessBeginPolygon(t, &polygon_tag);
    gluTessProperty(t, 12345, 0);
    gluTessEndPolygon(t);
    gluDeleteTess(t);

    /* The GLU 1.0 interface. */
    t = standard(0, 1);
    printf("old interface\n");
    nv = nc = 0;
    gluBeginPolygon(t);
    for (i = 0; i < 4; i++) vtx(t, square[2 * i], square[2 * i + 1], 0);
    gluNextContour(t, GLU_INTERIOR);
    for (i = 0; i < 4; i++) vtx(t, hole[2 * i], hole[2 * i + 1], 0);
    gluEndPolygon(t);
    printf("old interface, empty contour\n");
    nv = nc = 0;
    gluBeginPolygon(t);
    gluNextContour(t, GLU_EXTERIOR);
    for (i = 0; i < 5; i++) vtx(t, concave[2 * i], concave[2 * i + 1], 0);
    gluEndPolygon(t);

    /* Errors and properties. */
    printf("errors\n");
    nv = nc = 0;
    gluTessBeginContour(t); /* missing begin polygon */
    vtx(t, 0, 0, 0); vtx(t, 1, 0, 0); vtx(t, 1, 1, 0);
    gluTessEndPolygon(t); /* missing end contour */
    printf("errors 2\n");
    nv = nc = 0;
    gluTessBeginPolygon(t, NULL);
    vtx(t, 0, 0, 0); /* missing begin contour */
    vtx(t, 1, 0, 0); vtx(t, 1, 1, 0);
    gluTessBeginPolygon(t, NULL); /* missing end contour and end polygon */
    gluTessBeginContour(t);
    vtx(t, 0, 0, 0); vtx(t, 2e150, 0, 0); vtx(t, 1, -3e150, 0); /* too large */
    gluTessEndContour(t);
    gluTessEndPolygon(t);
    printf("properties\n");
    gluGetTessProperty(t, GLU_TESS_WINDING_RULE, &value); printf("  rule %g\n", value);
    gluGetTessProperty(t, GLU_TESS_BOUNDARY_ONLY, &value); printf("  boundary %g\n", value);
    gluGetTessProperty(t, GLU_TESS_TOLERANCE, &value); printf("  tolerance %g\n", value);
    gluTessProperty(t, GLU_TESS_TOLERANCE, 0.25);
    gluGetTessProperty(t, GLU_TESS_TOLERANCE, &value); printf("  tolerance %g\n", value);
    gluTessProperty(t, GLU_TESS_TOLERANCE, 2.0);
    gluTessProperty(t, GLU_TESS_TOLERANCE, -1.0);
    gluGetTessProperty(t, GLU_TESS_TOLERANCE, &value); printf("  tolerance %g\n", value);
    gluTessProperty(t, GLU_TESS_WINDING_RULE, GLU_TESS_WINDING_POSITIVE + 0.5);
    gluGetTessProperty(t, GLU_TESS_WINDING_RULE, &value); printf("  rule %g\n", value);
    gluTessProperty(t, GLU_TESS_WINDING_RULE, GLU_TESS_WINDING_NEGATIVE);
    gluGetTessProperty(t, GLU_TESS_WINDING_RULE, &value); printf("  rule %g\n", value);
    gluTessProperty(t, GLU_TESS_BOUNDARY_ONLY, 5);
    gluGetTessProperty(t, GLU_TESS_BOUNDARY_ONLY, &value); printf("  boundary %g\n", value);
    value = 99;
    gluGetTessProperty(t, GLU_TESS_BEGIN, &value); printf("  bad property %g\n", value);
    gluTessProperty(t, GLU_TESS_BEGIN, 1);
    gluTessCallback(t, GLU_TESS_WINDING_RULE, (fp)cb_begin);
    gluDeleteTess(t);

    /* More than 100 vertices (past the vertex cache): a circle and a wavy
     * star with many crossings. */
    t = standard(0, 1);
    printf("circle 150\n");
    nv = nc = 0;
    gluTessBeginPolygon(t, NULL);
    gluTessBeginContour(t);
    for (i = 0; i < 150; i++) vtx(t, 10 * cos(i * 2 * M_PI / 150), 10 * sin(i * 2 * M_PI / 150), 0);
    gluTessEndContour(t);
    gluTessEndPolygon(t);
    printf("wavy 120\n");
    nv = nc = 0;
    gluTessBeginPolygon(t, NULL);
    gluTessBeginContour(t);
    for (i = 0; i < 120; i++) {
        double a = i * 2 * M_PI / 120, rr = (i % 2) ? 3 : 10;
        vtx(t, rr * cos(a * 7), rr * sin(a * 7) + 0.01 * i, 0);
    }
    gluTessEndContour(t);
    gluTessEndPolygon(t);

    /* Random polygons, each rule: many intersections and coincidences. */
    for (k = 0; k < 40; k++) {
        int n = 3 + (int)(rnd() * 14), contours = 1 + (int)(rnd() * 3), c;
        r = k % 5;
        gluTessProperty(t, GLU_TESS_WINDING_RULE, rules[r]);
        gluTessProperty(t, GLU_TESS_BOUNDARY_ONLY, k % 7 == 3);
        printf("random %d (%s%s)\n", k, rule_names[r], k % 7 == 3 ? ", boundary" : "");
        nv = nc = 0;
        gluTessBeginPolygon(t, NULL);
        for (c = 0; c < contours; c++) {
            gluTessBeginContour(t);
            for (i = 0; i < n; i++) {
                /* Coordinates on a coarse grid, so vertices and edges coincide. */
                double x = floor(rnd() * 8), y = floor(rnd() * 8);
                vtx(t, x, y, 0);
            }
            gluTessEndContour(t);
        }
        gluTessEndPolygon(t);
    }
    for (k = 0; k < 30; k++) {
        int n = 3 + (int)(rnd() * 20), c;
        r = k % 5;
        gluTessProperty(t, GLU_TESS_WINDING_RULE, rules[r]);
        gluTessProperty(t, GLU_TESS_BOUNDARY_ONLY, 0);
        printf("random smooth %d (%s)\n", k, rule_names[r]);
        nv = nc = 0;
        gluTessBeginPolygon(t, NULL);
        for (c = 0; c < 2; c++) {
            gluTessBeginContour(t);
            for (i = 0; i < n; i++) vtx(t, rnd() * 10, rnd() * 10, rnd());
            gluTessEndContour(t);
        }
        gluTessEndPolygon(t);
    }
    gluDeleteTess(t);
    return 0;
}
