/*
 * shapes.h - geometry with normals for the lighting and viewing programs,
 * in the style of course code: immediate mode, one glNormal per vertex.
 */
#ifndef SOFTGL_C_TESTS_SHAPES_H
#define SOFTGL_C_TESTS_SHAPES_H

#include <GL/gl.h>
#include <math.h>

#ifndef M_PI
#define M_PI 3.14159265358979323846
#endif

/* A sphere of radius r around the origin: quad strips from pole to pole,
 * smooth normals. */
static void draw_sphere(float r, int slices, int stacks)
{
    int i, j;
    for (i = 0; i < stacks; i++) {
        float t0 = (float)(M_PI * i / stacks - M_PI / 2);
        float t1 = (float)(M_PI * (i + 1) / stacks - M_PI / 2);
        glBegin(GL_QUAD_STRIP);
        for (j = 0; j <= slices; j++) {
            float p = (float)(2 * M_PI * j / slices);
            float x0 = cosf(t0) * cosf(p), y0 = sinf(t0), z0 = cosf(t0) * sinf(p);
            float x1 = cosf(t1) * cosf(p), y1 = sinf(t1), z1 = cosf(t1) * sinf(p);
            glNormal3f(x1, y1, z1);
            glVertex3f(r * x1, r * y1, r * z1);
            glNormal3f(x0, y0, z0);
            glVertex3f(r * x0, r * y0, r * z0);
        }
        glEnd();
    }
}

/* The square [-s,s]^2 in the plane z = 0, facing +z, as an n x n grid of
 * quads so that per-vertex lighting has vertices to work with. */
static void draw_grid(float s, int n)
{
    int i, j;
    glNormal3f(0, 0, 1);
    for (j = 0; j < n; j++) {
        float y0 = -s + 2 * s * j / n, y1 = -s + 2 * s * (j + 1) / n;
        glBegin(GL_QUAD_STRIP);
        for (i = 0; i <= n; i++) {
            float x = -s + 2 * s * i / n;
            glVertex3f(x, y1, 0);
            glVertex3f(x, y0, 0);
        }
        glEnd();
    }
}

/* A cube of half-size s around the origin, one colour and normal per face
 * (the colours of the classic colour cube). */
static void draw_cube(float s)
{
    static const float n[6][3] = {{0, 0, 1}, {0, 0, -1}, {1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}};
    static const float c[6][3] = {{1, 0, 0}, {0, 1, 1}, {0, 1, 0}, {1, 0, 1}, {0, 0, 1}, {1, 1, 0}};
    /* Corners of each face, counter-clockwise seen from outside. */
    static const float v[6][4][3] = {
        {{-1, -1, 1}, {1, -1, 1}, {1, 1, 1}, {-1, 1, 1}},
        {{1, -1, -1}, {-1, -1, -1}, {-1, 1, -1}, {1, 1, -1}},
        {{1, -1, 1}, {1, -1, -1}, {1, 1, -1}, {1, 1, 1}},
        {{-1, -1, -1}, {-1, -1, 1}, {-1, 1, 1}, {-1, 1, -1}},
        {{-1, 1, 1}, {1, 1, 1}, {1, 1, -1}, {-1, 1, -1}},
        {{-1, -1, -1}, {1, -1, -1}, {1, -1, 1}, {-1, -1, 1}},
    };
    int f, k;
    glBegin(GL_QUADS);
    for (f = 0; f < 6; f++) {
        glColor3fv(c[f]);
        glNormal3fv(n[f]);
        for (k = 0; k < 4; k++)
            glVertex3f(s * v[f][k][0], s * v[f][k][1], s * v[f][k][2]);
    }
    glEnd();
}

/* Sets up one white light and a grey material, as most lighting programs do. */
static void default_material(void)
{
    GLfloat diffuse[] = {0.8f, 0.8f, 0.8f, 1.0f};
    GLfloat none[] = {0, 0, 0, 1};
    glMaterialfv(GL_FRONT_AND_BACK, GL_DIFFUSE, diffuse);
    glMaterialfv(GL_FRONT_AND_BACK, GL_SPECULAR, none);
}

/* A perspective camera at (0,0,5) looking at the origin. */
static void camera(float fovy, float aspect)
{
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    gluPerspective(fovy, aspect, 1.0, 20.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    gluLookAt(0, 0, 5, 0, 0, 0, 0, 1, 0);
}

#endif
