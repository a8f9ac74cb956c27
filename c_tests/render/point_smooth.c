/* GL_POINT_SMOOTH: sizes 1, 2.5, 4, 10 and 31 (a column each) drawn
 * unblended with alpha 0.6 (row 0), blended with GL_SRC_ALPHA,
 * GL_ONE_MINUS_SRC_ALPHA over a grey band (row 1), blended with a small
 * alpha, where the raised alpha near the centre shows most (row 2), and
 * under distance attenuation, which gives each point its own size, some
 * below 2 (row 3). Positions are off the pixel grid so that no pixel centre
 * lies exactly on a point's rim. */
#include "../common.h"
#include <GL/glext.h>

typedef void (*point_parameterfv)(GLenum, const GLfloat *);

static const float sizes[5] = {1.0f, 2.5f, 4.0f, 10.0f, 31.0f};

static void row(int r, float alpha)
{
    int i;
    for (i = 0; i < 5; i++) {
        float x = 48.0f * i + 24.3f, y = 48.0f * r + 24.2f;
        glPointSize(sizes[i]);
        glBegin(GL_POINTS);
        glColor4f(1.0f, 0.3f + 0.15f * i, 0.2f * r, alpha);
        glVertex2f(x, y);
        /* A second, smaller point beside the big ones. */
        if (i >= 3) {
            glColor4f(0.2f, 1.0f, 0.5f, alpha);
            glVertex2f(x - 19.6f, y + 19.7f);
        }
        glEnd();
    }
}

int main(int argc, char **argv)
{
    static const GLfloat attenuation[3] = {0.0f, 0.0f, 0.25f};
    static const GLfloat none[3] = {1.0f, 0.0f, 0.0f};
    point_parameterfv pfv = (point_parameterfv)OSMesaGetProcAddress("glPointParameterfv");
    int i;
    begin_test(argc, argv, 240, 192);
    glClearColor(0.0f, 0.0f, 0.2f, 0.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(0, 240, 0, 192, -1, 100);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    /* A grey band behind rows 1 and 2. */
    glColor4f(0.5f, 0.5f, 0.5f, 1.0f);
    glRectf(0, 60, 240, 130);

    glEnable(GL_POINT_SMOOTH);
    row(0, 0.6f);
    glEnable(GL_BLEND);
    glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
    row(1, 1.0f);
    row(2, 0.25f);

    /* Attenuated: size 31 at eye distances 4 to 49, sizes 15.5 down to
     * 1.3, each point on the view axis of its own viewport (where Mesa's
     * eye distance, |z_eye|, is the spec's), 0.3 and 0.2 pixels off the
     * viewport's centre. */
    pfv(GL_POINT_DISTANCE_ATTENUATION, attenuation);
    glPointSize(31.0f);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(-24.3, 23.7, -24.2, 23.8, -1, 100);
    glMatrixMode(GL_MODELVIEW);
    for (i = 0; i < 10; i++) {
        glViewport(24 * i - 12, 144, 48, 48);
        glBegin(GL_POINTS);
        glColor4f(1.0f, 1.0f - 0.1f * i, 0.1f * i, 0.8f);
        glVertex3f(0.0f, 0.0f, -4.0f - 5.0f * i);
        glEnd();
    }
    pfv(GL_POINT_DISTANCE_ATTENUATION, none);
    return end_test();
}
