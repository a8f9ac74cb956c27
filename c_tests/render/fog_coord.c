/* glFogCoord (GL 1.4, EXT_fog_coord) with GL_FOG_COORDINATE_SOURCE set to
 * GL_FOG_COORDINATE: three bands, bottom to top GL_LINEAR (start 1, end 9),
 * GL_EXP (density 0.35) and GL_EXP2 (density 0.25), under a perspective
 * view of a receding strip (so the coordinate's interpolation must be
 * perspective-correct). In each band: a strip whose fog coordinates run
 * from -2 to 12 along it, immediate mode; the same through
 * glFogCoordPointer and glDrawArrays; the same compiled into a display
 * list; and, last, the same strip with the source back at
 * GL_FRAGMENT_DEPTH (the coordinates then ignored). Lines and points take
 * their fog coordinates too. The strip's coordinates cross zero: Mesa fogs
 * by |coordinate| taken per vertex, so the near end is fogged as at 2. */
#define GL_GLEXT_PROTOTYPES
#include "../common.h"
#include <GL/glext.h>

#define N 8

static GLfloat verts[2 * N + 2][3];
static GLfloat coords[2 * N + 2];
static GLfloat colors[2 * N + 2][3];

static void make_strip(void)
{
    int i;
    for (i = 0; i <= N; i++) {
        float t = (float)i / N;
        float z = -1.0f - 14.0f * t;
        verts[2 * i][0] = -0.8f;
        verts[2 * i][1] = -1.0f;
        verts[2 * i][2] = z;
        verts[2 * i + 1][0] = 0.8f;
        verts[2 * i + 1][1] = -1.0f;
        verts[2 * i + 1][2] = z;
        coords[2 * i] = -2.0f + 14.0f * t;
        coords[2 * i + 1] = -2.0f + 14.0f * t * t;
        colors[2 * i][0] = 1.0f;
        colors[2 * i][1] = 0.9f - 0.5f * t;
        colors[2 * i][2] = 0.2f;
        colors[2 * i + 1][0] = 0.3f + 0.7f * t;
        colors[2 * i + 1][1] = 1.0f;
        colors[2 * i + 1][2] = 0.4f;
    }
}

static void strip_immediate(void)
{
    int i;
    glBegin(GL_QUAD_STRIP);
    for (i = 0; i < 2 * N + 2; i++) {
        glColor3fv(colors[i]);
        glFogCoordf(coords[i]);
        glVertex3fv(verts[i]);
    }
    glEnd();
}

static void strip_arrays(void)
{
    glEnableClientState(GL_VERTEX_ARRAY);
    glEnableClientState(GL_COLOR_ARRAY);
    glEnableClientState(GL_FOG_COORDINATE_ARRAY);
    glVertexPointer(3, GL_FLOAT, 0, verts);
    glColorPointer(3, GL_FLOAT, 0, colors);
    glFogCoordPointer(GL_FLOAT, 0, coords);
    glDrawArrays(GL_QUAD_STRIP, 0, 2 * N + 2);
    glDisableClientState(GL_FOG_COORDINATE_ARRAY);
    glDisableClientState(GL_COLOR_ARRAY);
    glDisableClientState(GL_VERTEX_ARRAY);
}

static void lines_and_points(void)
{
    int i;
    glBegin(GL_LINES);
    for (i = 0; i <= N; i++) {
        glColor3f(1, 1, 1);
        glFogCoordd(12.0 - 1.5 * i);
        glVertex3f(-0.9f, -0.2f, -1.0f - 1.5f * i);
        glFogCoordd(-1.0 + 1.5 * i);
        glVertex3f(0.9f, -0.2f, -1.0f - 1.5f * i);
    }
    glEnd();
    glPointSize(3);
    glBegin(GL_POINTS);
    for (i = 0; i <= N; i++) {
        glFogCoordf(1.2f * i);
        glVertex3f(-0.9f + 0.2f * i, 0.3f, -2.0f);
    }
    glEnd();
}

int main(int argc, char **argv)
{
    static const GLfloat fog_color[4] = {0.3f, 0.35f, 0.8f, 1.0f};
    static const GLenum modes[3] = {GL_LINEAR, GL_EXP, GL_EXP2};
    static const float density[3] = {1.0f, 0.35f, 0.25f};
    int k, c;
    begin_test(argc, argv, 256, 192);
    make_strip();
    glClearColor(0.1f, 0.1f, 0.1f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glEnable(GL_FOG);
    glFogfv(GL_FOG_COLOR, fog_color);
    glFogf(GL_FOG_START, 1.0f);
    glFogf(GL_FOG_END, 9.0f);
    glNewList(1, GL_COMPILE);
    strip_immediate();
    glEndList();
    for (k = 0; k < 3; k++) {
        glFogi(GL_FOG_MODE, modes[k]);
        glFogf(GL_FOG_DENSITY, density[k]);
        for (c = 0; c < 4; c++) {
            glViewport(64 * c, 64 * k, 64, 64);
            glMatrixMode(GL_PROJECTION);
            glLoadIdentity();
            gluPerspective(60, 1.0, 0.5, 40.0);
            glMatrixMode(GL_MODELVIEW);
            glLoadIdentity();
            glRotatef(10, 1, 0, 0);
            glFogi(GL_FOG_COORDINATE_SOURCE, c == 3 ? GL_FRAGMENT_DEPTH : GL_FOG_COORDINATE);
            if (c == 0)
                strip_immediate();
            else if (c == 1)
                strip_arrays();
            else
                glCallList(1);
            lines_and_points();
        }
    }
    return end_test();
}
