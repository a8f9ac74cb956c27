/* GL_EXT_provoking_vertex: the convention (default, set, bad enums, in no
 * attribute group, compiled into lists), whether quads follow it, and the
 * flat colours of every primitive type under both conventions, read back
 * from the framebuffer and from feedback (the vertex order, and the colour
 * of the vertex where that order puts the provoking one). */
#include "../common.h"

#ifndef GL_PROVOKING_VERTEX_EXT
#define GL_QUADS_FOLLOW_PROVOKING_VERTEX_CONVENTION_EXT 0x8E4C
#define GL_FIRST_VERTEX_CONVENTION_EXT 0x8E4D
#define GL_LAST_VERTEX_CONVENTION_EXT 0x8E4E
#define GL_PROVOKING_VERTEX_EXT 0x8E4F
#endif

typedef void (*ProvokingVertexFn)(GLenum);
static ProvokingVertexFn provoking_vertex;

/* Vertex i has the colour (i + 1) / 8 in red, so a flat colour names its
 * vertex. */
static void vertex(int i, float x, float y)
{
    glColor3f((float)(i + 1) / 8.0f, 0.0f, 0.0f);
    glVertex2f(x, y);
}

/* Each primitive type with 6 vertices on a 2 x 3 grid (x in {-0.6, 0.6},
 * y in {-0.6, 0, 0.6}) or in a hexagon, in feedback. */
static const struct {
    GLenum mode;
    const char *name;
} modes[] = {
    {GL_LINES, "lines"},         {GL_LINE_STRIP, "line_strip"},
    {GL_LINE_LOOP, "line_loop"}, {GL_TRIANGLES, "triangles"},
    {GL_TRIANGLE_STRIP, "triangle_strip"}, {GL_TRIANGLE_FAN, "triangle_fan"},
    {GL_QUADS, "quads"},         {GL_QUAD_STRIP, "quad_strip"},
    {GL_POLYGON, "polygon"},
};

static void draw(GLenum mode)
{
    static const float hexagon[6][2] = {{0.0f, -0.8f}, {0.7f, -0.4f}, {0.7f, 0.4f},
                                        {0.0f, 0.8f},  {-0.7f, 0.4f}, {-0.7f, -0.4f}};
    static const float strip[6][2] = {{-0.6f, -0.6f}, {0.6f, -0.6f}, {-0.6f, 0.0f},
                                      {0.6f, 0.0f},   {-0.6f, 0.6f}, {0.6f, 0.6f}};
    static const float quads[8][2] = {{-0.8f, -0.8f}, {-0.1f, -0.8f}, {-0.1f, -0.1f}, {-0.8f, -0.1f},
                                      {0.1f, 0.1f},   {0.8f, 0.1f},   {0.8f, 0.8f},   {0.1f, 0.8f}};
    int n = mode == GL_QUADS ? 8 : 6;
    int i;
    glBegin(mode);
    for (i = 0; i < n; i++) {
        const float *p = mode == GL_QUADS ? quads[i]
                         : (mode == GL_TRIANGLE_FAN || mode == GL_POLYGON || mode == GL_LINE_LOOP)
                             ? hexagon[i]
                             : strip[i];
        vertex(i, p[0], p[1]);
    }
    glEnd();
}

static void show_feedback(const char *convention, GLenum mode, const char *name)
{
    int first = convention[0] == 'f';
    GLfloat buf[1024];
    GLint n, i;
    glFeedbackBuffer(1024, GL_3D_COLOR, buf);
    glRenderMode(GL_FEEDBACK);
    draw(mode);
    n = glRenderMode(GL_RENDER);
    printf("feedback.%s.%s", convention, name);
    for (i = 0; i < n;) {
        GLint token = (GLint)buf[i++], count, k;
        if (token == GL_POLYGON_TOKEN) {
            count = (GLint)buf[i++];
            printf(" P");
        } else if (token == GL_LINE_TOKEN || token == GL_LINE_RESET_TOKEN) {
            count = 2;
            printf(" L");
        } else {
            printf(" ?%d", token);
            break;
        }
        for (k = 0; k < count; k++) {
            /* x y z r g b a: the window position. */
            printf(" (%g,%g)", buf[i], buf[i + 1]);
            i += 7;
        }
        /* Mesa feeds back each vertex's own colour even under GL_FLAT,
         * but puts the provoking vertex first or last (by the convention):
         * the colour there is the flat colour. */
        k = first ? count : 1;
        printf(" c%g", buf[i - 7 * k + 3] * 8.0f);
    }
    printf("\n");
}

/* The framebuffer after drawing `mode` flat: the red * 8 of a few pixels
 * on each primitive. */
static void show_pixels(const char *convention, GLenum mode, const char *name)
{
    GLubyte px[16 * 16 * 4];
    int x, y;
    glClear(GL_COLOR_BUFFER_BIT);
    draw(mode);
    glReadPixels(0, 0, 16, 16, GL_RGBA, GL_UNSIGNED_BYTE, px);
    printf("pixels.%s.%s", convention, name);
    for (y = 1; y < 16; y += 2) {
        for (x = 1; x < 16; x += 2) {
            int r = px[(y * 16 + x) * 4];
            printf(" %d", (r * 8 + 127) / 255);
        }
    }
    printf("\n");
}

int main(void)
{
    size_t m;
    begin_state_test();
    provoking_vertex = (ProvokingVertexFn)OSMesaGetProcAddress("glProvokingVertexEXT");
    if (!provoking_vertex) {
        printf("glProvokingVertexEXT missing\n");
        return 1;
    }
    SHOW_GET(GL_PROVOKING_VERTEX_EXT, 1);
    SHOW_GET(GL_QUADS_FOLLOW_PROVOKING_VERTEX_CONVENTION_EXT, 1);
    provoking_vertex(GL_FIRST_VERTEX_CONVENTION_EXT);
    show_error("first");
    SHOW_GET(GL_PROVOKING_VERTEX_EXT, 1);
    provoking_vertex(GL_FLAT);
    show_error("bad enum");
    SHOW_GET(GL_PROVOKING_VERTEX_EXT, 1);
    glPushAttrib(GL_LIGHTING_BIT);
    provoking_vertex(GL_LAST_VERTEX_CONVENTION_EXT);
    SHOW_GET(GL_PROVOKING_VERTEX_EXT, 1);
    glPopAttrib();
    printf("after GL_LIGHTING_BIT pop\n");
    SHOW_GET(GL_PROVOKING_VERTEX_EXT, 1);
    glPushAttrib(GL_ALL_ATTRIB_BITS & ~GL_LIGHTING_BIT);
    provoking_vertex(GL_LAST_VERTEX_CONVENTION_EXT);
    glPopAttrib();
    printf("after pop of all other bits\n");
    SHOW_GET(GL_PROVOKING_VERTEX_EXT, 1);
    glBegin(GL_POINTS);
    provoking_vertex(GL_LAST_VERTEX_CONVENTION_EXT);
    glEnd();
    show_error("inside begin/end");
    SHOW_GET(GL_PROVOKING_VERTEX_EXT, 1);

    glNewList(1, GL_COMPILE);
    provoking_vertex(GL_FIRST_VERTEX_CONVENTION_EXT);
    glEndList();
    printf("compiled into a list\n");
    SHOW_GET(GL_PROVOKING_VERTEX_EXT, 1);
    glCallList(1);
    printf("list called\n");
    SHOW_GET(GL_PROVOKING_VERTEX_EXT, 1);

    /* Smooth shading: the feedback order follows the convention too. */
    show_feedback("first.smooth", GL_TRIANGLE_FAN, "triangle_fan");
    show_feedback("first.smooth", GL_POLYGON, "polygon");
    glShadeModel(GL_FLAT);
    for (m = 0; m < sizeof modes / sizeof modes[0]; m++) {
        provoking_vertex(GL_LAST_VERTEX_CONVENTION_EXT);
        show_feedback("last", modes[m].mode, modes[m].name);
        show_pixels("last", modes[m].mode, modes[m].name);
        provoking_vertex(GL_FIRST_VERTEX_CONVENTION_EXT);
        show_feedback("first", modes[m].mode, modes[m].name);
        show_pixels("first", modes[m].mode, modes[m].name);
    }
    show_error("draw");
    return 0;
}
