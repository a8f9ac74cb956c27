/* Selection hit records: points, lines, triangles, quads and polygons, clipped
 * primitives and primitives wholly outside, culled polygons, the raster
 * position and glBitmap, name-stack changes between primitives, a display
 * list of name commands, hit depths across the depth range, and overflow.
 * A selection pass must also write no pixel. */
#include "feedback.h"

static GLuint buf[512];

static void pixels_untouched(const char *what)
{
    GLubyte px[16 * 16 * 4];
    int i, changed = 0;
    glReadPixels(0, 0, 16, 16, GL_RGBA, GL_UNSIGNED_BYTE, px);
    for (i = 0; i < 16 * 16 * 4; i++)
        if (px[i] != (i % 4 == 3 ? 255 : 0))
            changed++;
    printf("%s.changed_values %d\n", what, changed);
}

static void scene(void)
{
    static const GLubyte bits[2] = {0xff, 0xff};
    GLuint list;
    glInitNames();
    glPushName(10);
    glBegin(GL_POINTS);
    glVertex3f(0, 0, -2);
    glVertex3f(0.5f, 0.5f, -5);
    glEnd();
    glLoadName(11); /* a point outside: no hit */
    glBegin(GL_POINTS);
    glVertex3f(5, 0, -2);
    glEnd();
    glLoadName(12);
    glBegin(GL_LINES); /* clipped at the right side and the far plane */
    glVertex3f(0, 0, -2);
    glVertex3f(8, 0, -20);
    glEnd();
    glPushName(13);
    glBegin(GL_TRIANGLES); /* crossing the near plane */
    glVertex3f(-0.5f, -0.5f, -0.5f);
    glVertex3f(0.5f, -0.5f, -3);
    glVertex3f(0, 0.5f, -3);
    glEnd();
    glPopName();
    glLoadName(14);
    glBegin(GL_QUADS);
    glVertex3f(-0.5f, -0.5f, -2);
    glVertex3f(0.5f, -0.5f, -2);
    glVertex3f(0.5f, 0.5f, -4);
    glVertex3f(-0.5f, 0.5f, -4);
    glEnd();
    glLoadName(15);
    glEnable(GL_CULL_FACE); /* a back face, culled: no hit */
    glBegin(GL_TRIANGLES);
    glVertex3f(-0.5f, -0.5f, -2);
    glVertex3f(0, 0.5f, -2);
    glVertex3f(0.5f, -0.5f, -2);
    glEnd();
    glDisable(GL_CULL_FACE);
    glLoadName(16);
    glRasterPos3f(0, 0, -3);
    glLoadName(17);
    glRasterPos3f(0, 0, -30); /* beyond the far plane: invalid, no hit */
    glBitmap(8, 2, 0, 0, 1, 0, bits);
    glLoadName(18);
    glRasterPos3f(0.25f, 0, -6);
    glBitmap(8, 2, 0, 0, 1, 0, bits);
    /* Name commands from a display list. */
    list = glGenLists(1);
    glNewList(list, GL_COMPILE);
    glPushName(20);
    glPushName(21);
    glBegin(GL_POLYGON);
    glVertex3f(-0.2f, -0.2f, -9);
    glVertex3f(0.2f, -0.2f, -9);
    glVertex3f(0.3f, 0.1f, -9.5f);
    glVertex3f(0, 0.3f, -9.9f);
    glEnd();
    glPopName();
    glPopName();
    glEndList();
    glCallList(list);
    glDeleteLists(list, 1);
    /* Triangle strip with a hit, then a name change with no hit between. */
    glLoadName(30);
    glLoadName(31);
    glBegin(GL_TRIANGLE_STRIP);
    glVertex3f(-0.5f, -0.5f, -1.5f);
    glVertex3f(0.5f, -0.5f, -1.5f);
    glVertex3f(-0.5f, 0.5f, -2.5f);
    glVertex3f(0.5f, 0.5f, -2.5f);
    glEnd();
    /* Polygon mode: the outline's depths. */
    glLoadName(32);
    glPolygonMode(GL_FRONT_AND_BACK, GL_LINE);
    glBegin(GL_TRIANGLES);
    glVertex3f(-0.5f, -0.5f, -2);
    glVertex3f(0.5f, -0.5f, -2);
    glVertex3f(0, 0.5f, -7);
    glEnd();
    glPolygonMode(GL_FRONT_AND_BACK, GL_FILL);
    /* The hit left pending is written by glRenderMode. */
    glLoadName(33);
    glBegin(GL_POINTS);
    glVertex3f(0.1f, 0.1f, -1.25f);
    glEnd();
}

static void depths(void)
{
    /* Window depths 0, 1/2, 0.35 and the far end, under glOrtho(-1, 1). */
    glInitNames();
    glPushName(1);
    glBegin(GL_POINTS);
    glVertex3f(0, 0, 0);
    glEnd();
    glLoadName(2);
    glBegin(GL_POINTS);
    glVertex3f(0, 0, 1);
    glVertex3f(0, 0, 0.3f);
    glEnd();
    glLoadName(3);
    glBegin(GL_POINTS);
    glVertex3f(0, 0, -0.3f);
    glVertex3f(0, 0, 0.12345f);
    glEnd();
    glLoadName(4);
    glBegin(GL_LINES);
    glVertex3f(-0.5f, 0, 0.999999f);
    glVertex3f(0.5f, 0, -0.75f);
    glEnd();
    glLoadName(5);
    glBegin(GL_POINTS);
    glVertex3f(0, 0, -0.999999f);
    glEnd();
}

int main(void)
{
    GLint hits;
    begin_state_test();
    glClearColor(0, 0, 0, 1);
    glClear(GL_COLOR_BUFFER_BIT);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glFrustum(-1, 1, -1, 1, 1, 10);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();

    glSelectBuffer(512, buf);
    glRenderMode(GL_SELECT);
    glClearColor(1, 1, 1, 1);
    glClear(GL_COLOR_BUFFER_BIT); /* no effect while selecting */
    scene();
    hits = glRenderMode(GL_RENDER);
    show_hits("scene", buf, hits, 512);
    show_error("scene.error");
    pixels_untouched("scene");

    /* Overflow: the records that fit are kept, the count is -1. */
    memset(buf, 0, sizeof buf);
    glSelectBuffer(9, buf);
    glRenderMode(GL_SELECT);
    scene();
    hits = glRenderMode(GL_RENDER);
    printf("overflow.hits %d\n", hits);
    show_hits("overflow.first", buf, 1, 9);
    printf("overflow.after %u %u %u %u\n", buf[4], buf[5], buf[6], buf[7]);
    printf("overflow.beyond %u\n", buf[9]);

    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(-1, 1, -1, 1, -1, 1);
    glMatrixMode(GL_MODELVIEW);
    glSelectBuffer(512, buf);
    glRenderMode(GL_SELECT);
    depths();
    hits = glRenderMode(GL_RENDER);
    show_hits("depths", buf, hits, 512);
    glDepthRange(0.25, 0.5);
    glRenderMode(GL_SELECT);
    depths();
    hits = glRenderMode(GL_RENDER);
    show_hits("depth_range", buf, hits, 512);
    show_error("end");
    pixels_untouched("end");
    return 0;
}
