/* glPointParameter: points of size 24 along the view axis at eye distances
 * 2 to 16 under constant, linear and quadratic distance attenuation (a row
 * each), and a row that clamps the derived size to GL_POINT_SIZE_MIN/MAX,
 * with a fade threshold set (which, without multisampling, changes nothing).
 * Each point lies on the view axis of its own viewport, where the eye
 * distance is |z_eye| (how both Mesa drivers measure it). */
#include "../common.h"
#include <GL/glext.h>

typedef void (*point_parameterf)(GLenum, GLfloat);
typedef void (*point_parameterfv)(GLenum, const GLfloat *);

int main(int argc, char **argv)
{
    static const GLfloat rows[4][3] = {
        {1.0f, 0.0f, 0.0f}, {0.0f, 0.5f, 0.0f}, {0.0f, 0.0f, 0.25f}, {0.0f, 0.0f, 0.25f}};
    point_parameterf pf = (point_parameterf)OSMesaGetProcAddress("glPointParameterf");
    point_parameterfv pfv = (point_parameterfv)OSMesaGetProcAddress("glPointParameterfv");
    int row, i;
    begin_test(argc, argv, 256, 128);
    glClear(GL_COLOR_BUFFER_BIT);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glFrustum(-1, 1, -1, 1, 1, 100);
    glMatrixMode(GL_MODELVIEW);
    glPointSize(24);
    for (row = 0; row < 4; row++) {
        pfv(GL_POINT_DISTANCE_ATTENUATION, rows[row]);
        if (row == 3) {
            pf(GL_POINT_SIZE_MIN, 3.0f);
            pf(GL_POINT_SIZE_MAX, 9.5f);
            pf(GL_POINT_FADE_THRESHOLD_SIZE, 6.0f);
        }
        for (i = 0; i < 8; i++) {
            glViewport(32 * i, 32 * row, 32, 32);
            glBegin(GL_POINTS);
            glColor3f(1, (float)i / 7, (float)row / 3);
            glVertex3f(0, 0, -2.0f - 2.0f * i);
            glEnd();
        }
    }
    return end_test();
}
