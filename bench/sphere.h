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

#endif
