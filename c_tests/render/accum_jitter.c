/* Jittered accumulation antialiasing (the Red Book's accpersp idea): a lit,
 * depth-tested scene of a tilted square and two crossing triangles is drawn
 * eight times, the projection shifted by a sub-pixel jitter each time, and
 * added into the accumulation buffer with weight 1/8; GL_RETURN writes the
 * average. The left half returns the average, the right half (scissored)
 * the average at twice the weight, clamped to 1. */
#include "../common.h"

static const float jitter[8][2] = {{-0.334818f, 0.435331f}, {0.286438f, -0.393495f}, {0.459462f, 0.141540f},
                                   {-0.414498f, -0.192829f}, {-0.183790f, 0.082102f}, {-0.079263f, -0.317383f},
                                   {0.102254f, 0.299133f}, {0.164216f, -0.054399f}};

static void scene(void)
{
    static const GLfloat pos[4] = {1, 2, 3, 0};
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glLightfv(GL_LIGHT0, GL_POSITION, pos);
    glEnable(GL_COLOR_MATERIAL);
    glEnable(GL_DEPTH_TEST);
    glPushMatrix();
    glRotatef(30, 0, 0, 1);
    glRotatef(20, 1, 0, 0);
    glColor3f(0.9f, 0.6f, 0.2f);
    glNormal3f(0, 0, 1);
    glBegin(GL_QUADS);
    glVertex3f(-0.6f, -0.6f, 0);
    glVertex3f(0.6f, -0.6f, 0);
    glVertex3f(0.6f, 0.6f, 0);
    glVertex3f(-0.6f, 0.6f, 0);
    glEnd();
    glPopMatrix();
    glBegin(GL_TRIANGLES);
    glColor3f(0.2f, 0.4f, 1.0f);
    glNormal3f(0, 0.3f, 1);
    glVertex3f(-0.9f, -0.8f, 0.5f);
    glVertex3f(0.8f, -0.2f, -0.5f);
    glVertex3f(-0.3f, 0.9f, 0.2f);
    glColor3f(0.3f, 1.0f, 0.3f);
    glNormal3f(0.4f, 0, 1);
    glVertex3f(0.9f, 0.8f, 0.4f);
    glVertex3f(-0.7f, 0.1f, -0.4f);
    glVertex3f(0.2f, -0.9f, 0.3f);
    glEnd();
    glDisable(GL_LIGHTING);
    glDisable(GL_DEPTH_TEST);
}

int main(int argc, char **argv)
{
    const int w = 128, h = 96;
    int i;
    begin_accum_test(argc, argv, w, h);
    glClearColor(0.1f, 0.1f, 0.15f, 1);
    glClearAccum(0, 0, 0, 0);
    glClear(GL_ACCUM_BUFFER_BIT);
    for (i = 0; i < 8; i++) {
        glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
        glMatrixMode(GL_PROJECTION);
        glLoadIdentity();
        /* A shift of one pixel is 2/w in normalized device coordinates. */
        glTranslatef(jitter[i][0] * 2.0f / w, jitter[i][1] * 2.0f / h, 0);
        glOrtho(-1.333, 1.333, -1, 1, -2, 2);
        glMatrixMode(GL_MODELVIEW);
        glLoadIdentity();
        scene();
        glAccum(GL_ACCUM, 1.0f / 8);
    }
    glAccum(GL_RETURN, 1.0f);
    glEnable(GL_SCISSOR_TEST);
    glScissor(w / 2, 0, w / 2, h);
    glAccum(GL_RETURN, 2.0f);
    glDisable(GL_SCISSOR_TEST);
    return end_test();
}
