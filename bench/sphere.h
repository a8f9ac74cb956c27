/* sphere.h - the lecture's subdivided tetrahedron, shared by the sphere benchmarks. */
#ifndef SOFTGL_BENCH_SPHERE_H
#define SOFTGL_BENCH_SPHERE_H

#include "bench.h"

typedef GLfloat bench_point[3];

static void bench_normalize(GLfloat *p)
{
    double d = sqrt(p[0] * p[0] + p[1] * p[1] + p[2] * p[2]);
    if (d > 0.0) {
        p[0] /= d;
        p[1] /= d;
        p[2] /= d;
    }
}

/* the regular tetrahedron inscribed in the unit sphere, as in the lecture */
static bench_point bench_tetra[4] = {
    {0.0f, 0.0f, 1.0f},
    {0.0f, 0.942809f, -0.333333f},
    {-0.816497f, -0.471405f, -0.333333f},
    {0.816497f, -0.471405f, -0.333333f},
};

/* Appends the triangles of face (a, b, c) subdivided m times to out, x y z
 * per vertex, counting vertices in *count: the lecture's divide_triangle. */
static void bench_divide(GLfloat *out, size_t *count, const GLfloat *a, const GLfloat *b, const GLfloat *c, int m)
{
    bench_point v1, v2, v3;
    int j;
    if (m <= 0) {
        memcpy(out + *count * 3, a, sizeof(GLfloat) * 3);
        memcpy(out + *count * 3 + 3, b, sizeof(GLfloat) * 3);
        memcpy(out + *count * 3 + 6, c, sizeof(GLfloat) * 3);
        *count += 3;
        return;
    }
    for (j = 0; j < 3; j++) {
        v1[j] = a[j] + b[j];
        v2[j] = a[j] + c[j];
        v3[j] = b[j] + c[j];
    }
    bench_normalize(v1);
    bench_normalize(v2);
    bench_normalize(v3);
    bench_divide(out, count, a, v1, v2, m - 1);
    bench_divide(out, count, c, v2, v3, m - 1);
    bench_divide(out, count, b, v3, v1, m - 1);
    bench_divide(out, count, v1, v3, v2, m - 1);
}

/* The whole sphere, the four faces subdivided m times, appended to out
 * (room for 4 * 4^m triangles); returns the vertex count. */
static size_t bench_sphere(GLfloat *out, int m)
{
    size_t count = 0;
    bench_divide(out, &count, bench_tetra[0], bench_tetra[2], bench_tetra[3], m);
    bench_divide(out, &count, bench_tetra[0], bench_tetra[3], bench_tetra[1], m);
    bench_divide(out, &count, bench_tetra[0], bench_tetra[1], bench_tetra[2], m);
    bench_divide(out, &count, bench_tetra[1], bench_tetra[3], bench_tetra[2], m);
    return count;
}

#endif
