/* GLU tessellator pictures: a concave polygon, a star under the odd and
 * the nonzero winding rules, a square with a hole, a self-intersecting
 * bow-tie whose crossing is a combined vertex with interpolated colour,
 * overlapping contours under GLU_TESS_WINDING_ABS_GEQ_TWO, and a
 * boundary-only outline. The vertex callback is glVertex3dv on a
 * position followed by a colour, as course programs write it. */
#include "../common.h"

#ifndef CALLBACK
#define CALLBACK
#endif

typedef void (CALLBACK *fp)(void);

static GLdouble pool[512][6];
static int used;

static void CALLBACK vertex(void *data)
{
    const GLdouble *v = (const GLdouble *)data;
    glColor3dv(v + 3);
    glVertex3dv(v);
}

static void CALLBACK combine(GLdouble c[3], void *d[4], GLfloat w[4], void **out)
{
    GLdouble *v = pool[used++];
    int i, k;
    v[0] = c[0];
    v[1] = c[1];
    v[2] = c[2];
    for (k = 3; k < 6; k++) {
        v[k] = 0;
        for (i = 0; i < 4; i++)
            if (d[i]) v[k] += w[i] * ((GLdouble *)d[i])[k];
    }
    *out = v;
}

/* n points (x, y pairs), offset by (ox, oy) and coloured by position. */
static void points(GLUtesselator *t, const double *xy, int n, double ox, double oy, double scale)
{
    int i;
    for (i = 0; i < n; i++) {
        GLdouble *v = pool[used++];
        v[0] = ox + scale * xy[2 * i];
        v[1] = oy + scale * xy[2 * i + 1];
        v[2] = 0;
        v[3] = 0.3 + 0.7 * xy[2 * i] / 4;
        v[4] = 0.3 + 0.7 * xy[2 * i + 1] / 4;
        v[5] = 1.0 - 0.5 * xy[2 * i] / 4;
        gluTessVertex(t, v, v);
    }
}

static void contour(GLUtesselator *t, const double *xy, int n, double ox, double oy, double scale)
{
    gluTessBeginContour(t);
    points(t, xy, n, ox, oy, scale);
    gluTessEndContour(t);
}

int main(int argc, char **argv)
{
    static const double concave[] = {0, 0, 4, 0, 4, 4, 2, 1, 0, 4};
    static const double star[] = {2, 4, 3.18, 0.38, 0.1, 2.62, 3.9, 2.62, 0.82, 0.38};
    static const double square[] = {0, 0, 4, 0, 4, 4, 0, 4};
    static const double hole[] = {1, 1, 1, 3, 3, 3, 3, 1};
    static const double bowtie[] = {0, 0, 4, 4, 4, 0, 0, 4};
    static const double overlap[] = {1.5, 1.5, 4, 1.5, 4, 4, 1.5, 4};
    GLUtesselator *t;

    begin_test(argc, argv, 128, 128);
    pixel_projection(128, 128);
    glShadeModel(GL_SMOOTH);
    glClear(GL_COLOR_BUFFER_BIT);

    t = gluNewTess();
    gluTessCallback(t, GLU_TESS_BEGIN, (fp)glBegin);
    gluTessCallback(t, GLU_TESS_VERTEX, (fp)vertex);
    gluTessCallback(t, GLU_TESS_END, (fp)glEnd);
    gluTessCallback(t, GLU_TESS_COMBINE, (fp)combine);

    gluTessBeginPolygon(t, NULL);
    contour(t, concave, 5, 4, 88, 9);
    gluTessEndPolygon(t);

    gluTessBeginPolygon(t, NULL);
    contour(t, star, 5, 46, 88, 9);
    gluTessEndPolygon(t);

    gluTessProperty(t, GLU_TESS_WINDING_RULE, GLU_TESS_WINDING_NONZERO);
    gluTessBeginPolygon(t, NULL);
    contour(t, star, 5, 88, 88, 9);
    gluTessEndPolygon(t);

    gluTessProperty(t, GLU_TESS_WINDING_RULE, GLU_TESS_WINDING_ODD);
    gluTessBeginPolygon(t, NULL);
    contour(t, square, 4, 4, 46, 9);
    contour(t, hole, 4, 4, 46, 9);
    gluTessEndPolygon(t);

    gluTessBeginPolygon(t, NULL);
    contour(t, bowtie, 4, 46, 46, 9);
    gluTessEndPolygon(t);

    gluTessProperty(t, GLU_TESS_WINDING_RULE, GLU_TESS_WINDING_ABS_GEQ_TWO);
    gluTessBeginPolygon(t, NULL);
    contour(t, square, 4, 88, 46, 9);
    contour(t, overlap, 4, 88, 46, 9);
    gluTessEndPolygon(t);

    gluTessProperty(t, GLU_TESS_WINDING_RULE, GLU_TESS_WINDING_ODD);
    gluTessProperty(t, GLU_TESS_BOUNDARY_ONLY, GL_TRUE);
    gluTessBeginPolygon(t, NULL);
    contour(t, square, 4, 4, 4, 9);
    contour(t, hole, 4, 4, 4, 9);
    gluTessEndPolygon(t);
    gluTessBeginPolygon(t, NULL);
    contour(t, star, 5, 46, 4, 9);
    gluTessEndPolygon(t);

    /* The GLU 1.0 interface, filled. */
    gluTessProperty(t, GLU_TESS_BOUNDARY_ONLY, GL_FALSE);
    gluBeginPolygon(t);
    points(t, square, 4, 88, 4, 9);
    gluNextContour(t, GLU_INTERIOR);
    points(t, hole, 4, 88, 4, 9);
    gluEndPolygon(t);
    gluDeleteTess(t);
    return end_test();
}
