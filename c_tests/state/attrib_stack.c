/* The attribute stacks (OpenGL 1.5 §6.1.14): glPushAttrib/glPopAttrib and
 * glPushClientAttrib/glPopClientAttrib.
 *
 * For each group mask: every piece of state is set to values "A", pushed
 * with the mask, set to values "B", popped, and printed. The lines show which
 * state the group restored (A) and which it left alone (B). Also: the stack
 * depths and their limits (overflow, underflow), the calls between glBegin and
 * glEnd, nested pushes, pushes and pops compiled into display lists (the
 * client ones run at once), colour material across pops, and the client
 * groups with pixel storage and vertex arrays.
 *
 * Mesa departs from the spec in two ways (tests/c_state.rs allows those
 * lines to differ; tests/analytic.rs checks softgl's): values still pending
 * in Mesa at glPopAttrib are applied after the restore (see apply_pending()
 * and mesa_pending_values()), and glPopAttrib(GL_ENABLE_BIT) leaves the
 * GL_LIGHTi enables as they are (the GL_ENABLE_BIT.GL_LIGHTi lines).
 *
 * glWindowPos is OpenGL 1.4: it comes from glext.h with GL_GLEXT_PROTOTYPES.
 */
#define GL_GLEXT_PROTOTYPES 1
#include "../common.h"
#include <GL/glext.h>

#ifndef GL_CURRENT_RASTER_SECONDARY_COLOR
#define GL_CURRENT_RASTER_SECONDARY_COLOR 0x845F
#endif

static const char *tag = "";

/* name value... through glGetFloatv, rounded to 4 decimals. */
static void pf(const char *name, GLenum pname, int n)
{
    GLfloat v[16];
    int i;
    for (i = 0; i < 16; i++)
        v[i] = -999.0f;
    glGetFloatv(pname, v);
    printf("%s.%s", tag, name);
    for (i = 0; i < n; i++)
        print_approx(v[i]);
    printf("\n");
}

/* name value... through glGetIntegerv (enumerants, integers). */
static void pi(const char *name, GLenum pname, int n)
{
    GLint v[16];
    int i;
    for (i = 0; i < 16; i++)
        v[i] = SENTINEL_I;
    glGetIntegerv(pname, v);
    printf("%s.%s", tag, name);
    for (i = 0; i < n; i++)
        printf(" %d", v[i]);
    printf("\n");
}

static void pe(const char *name, GLenum cap)
{
    printf("%s.%s.enabled %d\n", tag, name, glIsEnabled(cap));
}

static void plight(const char *name, GLenum light, GLenum pname, int n)
{
    GLfloat v[4] = {-999, -999, -999, -999};
    int i;
    glGetLightfv(light, pname, v);
    printf("%s.%s", tag, name);
    for (i = 0; i < n; i++)
        print_approx(v[i]);
    printf("\n");
}

static void pmat(const char *name, GLenum face, GLenum pname, int n)
{
    GLfloat v[4] = {-999, -999, -999, -999};
    int i;
    glGetMaterialfv(face, pname, v);
    printf("%s.%s", tag, name);
    for (i = 0; i < n; i++)
        print_approx(v[i]);
    printf("\n");
}

#define PF(p, n) pf(#p, p, n)
#define PI(p, n) pi(#p, p, n)
#define PE(c) pe(#c, c)

/* Every capability softgl records, with the group the spec puts it in. */
static const struct {
    const char *name;
    GLenum cap;
} caps[] = {
    {"GL_ALPHA_TEST", GL_ALPHA_TEST},            /* color buffer */
    {"GL_BLEND", GL_BLEND},                      /* color buffer */
    {"GL_DITHER", GL_DITHER},                    /* color buffer */
    {"GL_COLOR_LOGIC_OP", GL_COLOR_LOGIC_OP},    /* color buffer */
    {"GL_INDEX_LOGIC_OP", GL_INDEX_LOGIC_OP},    /* color buffer */
    {"GL_POINT_SMOOTH", GL_POINT_SMOOTH},        /* point */
    {"GL_LINE_SMOOTH", GL_LINE_SMOOTH},          /* line */
    {"GL_LINE_STIPPLE", GL_LINE_STIPPLE},        /* line */
    {"GL_CULL_FACE", GL_CULL_FACE},              /* polygon */
    {"GL_POLYGON_SMOOTH", GL_POLYGON_SMOOTH},    /* polygon */
    {"GL_POLYGON_STIPPLE", GL_POLYGON_STIPPLE},  /* polygon */
    {"GL_POLYGON_OFFSET_FILL", GL_POLYGON_OFFSET_FILL},
    {"GL_POLYGON_OFFSET_LINE", GL_POLYGON_OFFSET_LINE},
    {"GL_POLYGON_OFFSET_POINT", GL_POLYGON_OFFSET_POINT},
    {"GL_LIGHTING", GL_LIGHTING},                /* lighting */
    {"GL_LIGHT0", GL_LIGHT0},
    {"GL_LIGHT1", GL_LIGHT1},
    {"GL_LIGHT7", GL_LIGHT7},
    {"GL_COLOR_MATERIAL", GL_COLOR_MATERIAL},
    {"GL_DEPTH_TEST", GL_DEPTH_TEST},            /* depth buffer */
    {"GL_STENCIL_TEST", GL_STENCIL_TEST},        /* stencil buffer */
    {"GL_NORMALIZE", GL_NORMALIZE},              /* transform */
    {"GL_RESCALE_NORMAL", GL_RESCALE_NORMAL},
    {"GL_CLIP_PLANE0", GL_CLIP_PLANE0},
    {"GL_CLIP_PLANE5", GL_CLIP_PLANE5},
    {"GL_SCISSOR_TEST", GL_SCISSOR_TEST},        /* scissor */
    {"GL_FOG", GL_FOG},                          /* fog */
    {"GL_TEXTURE_1D", GL_TEXTURE_1D},            /* texture */
    {"GL_TEXTURE_2D", GL_TEXTURE_2D},
    {"GL_TEXTURE_3D", GL_TEXTURE_3D},
    {"GL_TEXTURE_CUBE_MAP", GL_TEXTURE_CUBE_MAP},
    {"GL_TEXTURE_GEN_S", GL_TEXTURE_GEN_S},
    {"GL_TEXTURE_GEN_Q", GL_TEXTURE_GEN_Q},
    {"GL_AUTO_NORMAL", GL_AUTO_NORMAL},          /* eval */
    {"GL_MAP1_VERTEX_3", GL_MAP1_VERTEX_3},
    {"GL_MAP2_COLOR_4", GL_MAP2_COLOR_4},
    {"GL_MULTISAMPLE", GL_MULTISAMPLE},          /* multisample */
    {"GL_SAMPLE_ALPHA_TO_COVERAGE", GL_SAMPLE_ALPHA_TO_COVERAGE},
    {"GL_SAMPLE_COVERAGE", GL_SAMPLE_COVERAGE},
};
#define NCAPS ((int)(sizeof caps / sizeof caps[0]))

/* State A is the opposite of state B for every capability: A enables the
 * even entries, B the odd ones. */
static void set_caps(int odd)
{
    int i;
    for (i = 0; i < NCAPS; i++) {
        if ((i % 2 == 1) == odd)
            glEnable(caps[i].cap);
        else
            glDisable(caps[i].cap);
    }
}

/* Mesa keeps current values and materials set outside glBegin/glEnd
 * pending until something is drawn, and glPopAttrib does not apply them
 * first: with some masks they then land on top of the restored values
 * (mesa_pending_values() shows it). Drawing a point applies them, as drawing
 * between the push and the pop does in a real program; the tests below draw
 * one before each pop, and before enabling colour material after glMaterial
 * calls (where Mesa's results also depend on what is pending), so that they
 * show the groups alone. */
static void apply_pending(void)
{
    glBegin(GL_POINTS);
    glVertex2f(0.0f, 0.0f);
    glEnd();
}

/* Sets every piece of state to its A (b = 0) or B (b = 1) value, in an
 * order that makes the result independent of the state before: capabilities
 * off, then the viewport (which the raster position depends on), the
 * current values and the raster position, the rest, and the capabilities
 * last. Pending materials are applied before colour material is enabled. */
static void set_state(int b)
{
    GLfloat l_amb[4] = {0.1f, 0.2f, 0.3f, 1.0f}, l_dif[4] = {0.9f, 0.8f, 0.7f, 1.0f};
    GLfloat l_spec[4] = {0.5f, 0.5f, 0.25f, 1.0f}, l_pos[4] = {1, 2, 3, 1};
    GLfloat l_dir[3] = {0, -1, 0};
    GLfloat m_amb[4] = {0.3f, 0.1f, 0.1f, 1.0f}, m_dif[4] = {0.1f, 0.6f, 0.2f, 1.0f};
    GLfloat m_spec[4] = {0.7f, 0.7f, 0.7f, 1.0f}, m_emi[4] = {0.05f, 0.0f, 0.1f, 1.0f};
    GLfloat m_femi[4] = {0.0f, 0.1f, 0.2f, 1.0f}, m_bdif[4] = {0.4f, 0.4f, 0.2f, 1.0f};
    GLfloat model_amb[4] = {0.3f, 0.3f, 0.4f, 1.0f};
    float k = b ? 0.5f : 1.0f;
    int i;
    for (i = 0; i < 4; i++) {
        l_amb[i] *= k;
        l_dif[i] *= k;
        m_amb[i] *= k;
        m_dif[i] *= k;
        m_emi[i] *= k;
        m_femi[i] *= k;
        m_bdif[i] *= k;
        model_amb[i] *= k;
    }
    l_pos[0] = b ? -4.0f : 1.0f;
    l_dir[2] = b ? 1.0f : 0.0f;

    for (i = 0; i < NCAPS; i++)
        glDisable(caps[i].cap);
    /* viewport */
    glViewport(b ? 5 : 1, 2, b ? 7 : 12, 14);
    glDepthRange(b ? 0.5 : 0.125, b ? 0.75 : 1.0);
    /* current */
    glColor4f(0.25f * (1 + b), 0.5f, 0.75f, 1.0f - 0.5f * b);
    glNormal3f(0.0f, b ? -1.0f : 0.6f, 0.8f);
    glTexCoord4f(0.5f + b, 0.25f, 0.125f, 1.0f);
    glEdgeFlag(b ? GL_FALSE : GL_TRUE);
    if (b)
        glWindowPos3f(3.0f, 4.0f, 0.5f);
    else
        glRasterPos3f(0.5f, 0.25f, 0.0f);
    /* point, line */
    glPointSize(b ? 7.0f : 3.0f);
    glLineWidth(b ? 4.0f : 2.0f);
    glLineStipple(b ? 5 : 2, b ? 0x0f0f : 0x3333);
    /* polygon */
    glCullFace(b ? GL_FRONT_AND_BACK : GL_FRONT);
    glFrontFace(b ? GL_CCW : GL_CW);
    glPolygonMode(GL_FRONT, b ? GL_POINT : GL_LINE);
    glPolygonMode(GL_BACK, b ? GL_FILL : GL_LINE);
    /* lighting */
    glLightfv(GL_LIGHT1, GL_AMBIENT, l_amb);
    glLightfv(GL_LIGHT1, GL_DIFFUSE, l_dif);
    glLightfv(GL_LIGHT1, GL_SPECULAR, l_spec);
    glLightfv(GL_LIGHT1, GL_POSITION, l_pos);
    glLightfv(GL_LIGHT1, GL_SPOT_DIRECTION, l_dir);
    glLightf(GL_LIGHT1, GL_SPOT_EXPONENT, b ? 10.0f : 2.0f);
    glLightf(GL_LIGHT1, GL_SPOT_CUTOFF, b ? 180.0f : 45.0f);
    glLightf(GL_LIGHT1, GL_CONSTANT_ATTENUATION, b ? 2.0f : 1.0f);
    glLightf(GL_LIGHT1, GL_LINEAR_ATTENUATION, b ? 0.5f : 0.0f);
    glLightf(GL_LIGHT1, GL_QUADRATIC_ATTENUATION, b ? 0.0f : 0.25f);
    glLightModelfv(GL_LIGHT_MODEL_AMBIENT, model_amb);
    glLightModeli(GL_LIGHT_MODEL_LOCAL_VIEWER, b);
    glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, !b);
    glLightModeli(GL_LIGHT_MODEL_COLOR_CONTROL, b ? GL_SEPARATE_SPECULAR_COLOR : GL_SINGLE_COLOR);
    glShadeModel(b ? GL_FLAT : GL_SMOOTH);
    glColorMaterial(b ? GL_FRONT : GL_BACK, b ? GL_EMISSION : GL_DIFFUSE);
    glMaterialfv(GL_FRONT, GL_AMBIENT, m_amb);
    glMaterialfv(GL_FRONT, GL_DIFFUSE, m_dif);
    glMaterialfv(GL_BACK, GL_SPECULAR, m_spec);
    glMaterialfv(GL_BACK, GL_EMISSION, m_emi);
    glMaterialfv(GL_FRONT, GL_EMISSION, m_femi);
    glMaterialfv(GL_BACK, GL_DIFFUSE, m_bdif);
    glMaterialf(GL_FRONT, GL_SHININESS, b ? 64.0f : 8.0f);
    /* depth, stencil */
    glDepthFunc(b ? GL_GEQUAL : GL_LEQUAL);
    glClearDepth(b ? 0.75 : 0.25);
    glDepthMask(b ? GL_FALSE : GL_TRUE);
    glClearStencil(b ? 9 : 3);
    /* transform */
    glMatrixMode(b ? GL_TEXTURE : GL_PROJECTION);
    /* color buffer */
    glClearColor(0.2f * (1 + b), 0.4f, 0.6f, 1.0f - 0.5f * b);
    glColorMask(GL_TRUE, b ? GL_FALSE : GL_TRUE, GL_TRUE, b ? GL_TRUE : GL_FALSE);
    glDrawBuffer(b ? GL_NONE : GL_FRONT);
    /* hints */
    glHint(GL_PERSPECTIVE_CORRECTION_HINT, b ? GL_FASTEST : GL_NICEST);
    glHint(GL_POINT_SMOOTH_HINT, b ? GL_NICEST : GL_FASTEST);
    glHint(GL_LINE_SMOOTH_HINT, b ? GL_DONT_CARE : GL_NICEST);
    glHint(GL_POLYGON_SMOOTH_HINT, b ? GL_FASTEST : GL_DONT_CARE);
    glHint(GL_FOG_HINT, b ? GL_NICEST : GL_FASTEST);
    /* list */
    glListBase(b ? 200 : 100);
    /* scissor */
    glScissor(b ? 4 : 1, 2, b ? 5 : 3, 6);
    /* pixel mode */
    glReadBuffer(b ? GL_FRONT_LEFT : GL_FRONT);
    apply_pending();
    set_caps(b);
}

static void print_state(void)
{
    int i;
    /* current */
    PF(GL_CURRENT_COLOR, 4);
    PF(GL_CURRENT_SECONDARY_COLOR, 4);
    PF(GL_CURRENT_NORMAL, 3);
    PF(GL_CURRENT_TEXTURE_COORDS, 4);
    PI(GL_EDGE_FLAG, 1);
    PF(GL_CURRENT_RASTER_POSITION, 4);
    PI(GL_CURRENT_RASTER_POSITION_VALID, 1);
    PF(GL_CURRENT_RASTER_COLOR, 4);
    PF(GL_CURRENT_RASTER_SECONDARY_COLOR, 4);
    PF(GL_CURRENT_RASTER_DISTANCE, 1);
    PF(GL_CURRENT_RASTER_TEXTURE_COORDS, 4);
    /* point, line, polygon */
    PF(GL_POINT_SIZE, 1);
    PF(GL_LINE_WIDTH, 1);
    PI(GL_LINE_STIPPLE_PATTERN, 1);
    PI(GL_LINE_STIPPLE_REPEAT, 1);
    PI(GL_CULL_FACE_MODE, 1);
    PI(GL_FRONT_FACE, 1);
    PI(GL_POLYGON_MODE, 2);
    /* lighting */
    plight("light1.ambient", GL_LIGHT1, GL_AMBIENT, 4);
    plight("light1.diffuse", GL_LIGHT1, GL_DIFFUSE, 4);
    plight("light1.specular", GL_LIGHT1, GL_SPECULAR, 4);
    plight("light1.position", GL_LIGHT1, GL_POSITION, 4);
    plight("light1.spot_direction", GL_LIGHT1, GL_SPOT_DIRECTION, 3);
    plight("light1.spot_exponent", GL_LIGHT1, GL_SPOT_EXPONENT, 1);
    plight("light1.spot_cutoff", GL_LIGHT1, GL_SPOT_CUTOFF, 1);
    plight("light1.constant", GL_LIGHT1, GL_CONSTANT_ATTENUATION, 1);
    plight("light1.linear", GL_LIGHT1, GL_LINEAR_ATTENUATION, 1);
    plight("light1.quadratic", GL_LIGHT1, GL_QUADRATIC_ATTENUATION, 1);
    PF(GL_LIGHT_MODEL_AMBIENT, 4);
    PI(GL_LIGHT_MODEL_LOCAL_VIEWER, 1);
    PI(GL_LIGHT_MODEL_TWO_SIDE, 1);
    PI(GL_LIGHT_MODEL_COLOR_CONTROL, 1);
    PI(GL_SHADE_MODEL, 1);
    PI(GL_COLOR_MATERIAL_FACE, 1);
    PI(GL_COLOR_MATERIAL_PARAMETER, 1);
    pmat("front.ambient", GL_FRONT, GL_AMBIENT, 4);
    pmat("front.diffuse", GL_FRONT, GL_DIFFUSE, 4);
    pmat("front.specular", GL_FRONT, GL_SPECULAR, 4);
    pmat("front.emission", GL_FRONT, GL_EMISSION, 4);
    pmat("front.shininess", GL_FRONT, GL_SHININESS, 1);
    pmat("back.diffuse", GL_BACK, GL_DIFFUSE, 4);
    pmat("back.specular", GL_BACK, GL_SPECULAR, 4);
    pmat("back.emission", GL_BACK, GL_EMISSION, 4);
    /* depth, stencil, viewport, transform */
    PI(GL_DEPTH_FUNC, 1);
    PF(GL_DEPTH_CLEAR_VALUE, 1);
    PI(GL_DEPTH_WRITEMASK, 1);
    PI(GL_STENCIL_CLEAR_VALUE, 1);
    PI(GL_VIEWPORT, 4);
    PF(GL_DEPTH_RANGE, 2);
    PI(GL_MATRIX_MODE, 1);
    /* color buffer, hints, list, scissor, pixel mode */
    PF(GL_COLOR_CLEAR_VALUE, 4);
    PI(GL_COLOR_WRITEMASK, 4);
    PI(GL_DRAW_BUFFER, 1);
    PI(GL_PERSPECTIVE_CORRECTION_HINT, 1);
    PI(GL_POINT_SMOOTH_HINT, 1);
    PI(GL_LINE_SMOOTH_HINT, 1);
    PI(GL_POLYGON_SMOOTH_HINT, 1);
    PI(GL_FOG_HINT, 1);
    PI(GL_LIST_BASE, 1);
    PI(GL_SCISSOR_BOX, 4);
    PI(GL_READ_BUFFER, 1);
    /* the enables */
    for (i = 0; i < NCAPS; i++)
        pe(caps[i].name, caps[i].cap);
    /* never part of a server group */
    PI(GL_MODELVIEW_STACK_DEPTH, 1);
    PI(GL_UNPACK_ALIGNMENT, 1);
    PI(GL_VERTEX_ARRAY_STRIDE, 1);
    show_error("errors");
}

/* Sets A, pushes `mask`, sets B, pops, prints. */
static void check_group(const char *name, GLbitfield mask)
{
    GLint depth;
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    set_state(0);
    glPushAttrib(mask);
    glGetIntegerv(GL_ATTRIB_STACK_DEPTH, &depth);
    printf("%s.depth_after_push %d\n", name, depth);
    /* The matrix stacks are no part of any group. */
    glMatrixMode(GL_MODELVIEW);
    glPushMatrix();
    glTranslatef(10, 0, 0);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 2);
    set_state(1);
    apply_pending();
    glPopAttrib();
    glGetIntegerv(GL_ATTRIB_STACK_DEPTH, &depth);
    printf("%s.depth_after_pop %d\n", name, depth);
    tag = name;
    print_state();
    tag = "";
    glMatrixMode(GL_MODELVIEW);
    glPopMatrix();
    glPixelStorei(GL_UNPACK_ALIGNMENT, 4);
    show_error("cleanup");
}

static void depths(const char *what)
{
    GLint s = -1, c = -1;
    glGetIntegerv(GL_ATTRIB_STACK_DEPTH, &s);
    glGetIntegerv(GL_CLIENT_ATTRIB_STACK_DEPTH, &c);
    printf("%s.depths %d %d\n", what, s, c);
}

static void limits(void)
{
    GLint max = 0, i;
    SHOW_GET(GL_ATTRIB_STACK_DEPTH, 1);
    SHOW_GET(GL_CLIENT_ATTRIB_STACK_DEPTH, 1);
    SHOW_GET(GL_MAX_ATTRIB_STACK_DEPTH, 1);
    SHOW_GET(GL_MAX_CLIENT_ATTRIB_STACK_DEPTH, 1);
    glPopAttrib();
    show_error("glPopAttrib(empty)");
    glPopClientAttrib();
    show_error("glPopClientAttrib(empty)");

    glGetIntegerv(GL_MAX_ATTRIB_STACK_DEPTH, &max);
    glLineWidth(1.0f);
    for (i = 0; i < max; i++) {
        glPushAttrib(GL_LINE_BIT);
        glLineWidth(2.0f + i);
    }
    show_error("glPushAttrib(to max)");
    SHOW_GET(GL_ATTRIB_STACK_DEPTH, 1);
    glPushAttrib(GL_LINE_BIT);
    show_error("glPushAttrib(past max)");
    SHOW_GET(GL_ATTRIB_STACK_DEPTH, 1);
    glLineWidth(99.0f);
    glPopAttrib(); /* restores what the 16th push saved */
    SHOW_GET(GL_LINE_WIDTH, 1);
    for (i = 1; i < max; i++)
        glPopAttrib();
    show_error("glPopAttrib(to empty)");
    SHOW_GET(GL_LINE_WIDTH, 1);
    glPopAttrib();
    show_error("glPopAttrib(past empty)");

    glGetIntegerv(GL_MAX_CLIENT_ATTRIB_STACK_DEPTH, &max);
    for (i = 0; i < max; i++) {
        glPushClientAttrib(GL_CLIENT_PIXEL_STORE_BIT);
        glPixelStorei(GL_PACK_ROW_LENGTH, 10 + i);
    }
    show_error("glPushClientAttrib(to max)");
    SHOW_GET(GL_CLIENT_ATTRIB_STACK_DEPTH, 1);
    glPushClientAttrib(GL_CLIENT_PIXEL_STORE_BIT);
    show_error("glPushClientAttrib(past max)");
    SHOW_GET(GL_CLIENT_ATTRIB_STACK_DEPTH, 1);
    glPopClientAttrib();
    SHOW_GET(GL_PACK_ROW_LENGTH, 1);
    for (i = 1; i < max; i++)
        glPopClientAttrib();
    show_error("glPopClientAttrib(to empty)");
    SHOW_GET(GL_PACK_ROW_LENGTH, 1);
    glPopClientAttrib();
    show_error("glPopClientAttrib(past empty)");
    depths("limits.end");
}

static void begin_end(void)
{
    glBegin(GL_POINTS);
    glPushAttrib(GL_ALL_ATTRIB_BITS);
    glEnd();
    show_error("glPushAttrib(inside begin)");
    depths("begin_end.push");
    glBegin(GL_POINTS);
    glPushClientAttrib(GL_CLIENT_ALL_ATTRIB_BITS);
    glEnd();
    show_error("glPushClientAttrib(inside begin)");
    depths("begin_end.push_client");

    glPushAttrib(GL_LINE_BIT);
    glPushClientAttrib(GL_CLIENT_PIXEL_STORE_BIT);
    glLineWidth(3.0f);
    glPixelStorei(GL_PACK_ALIGNMENT, 8);
    glBegin(GL_POINTS);
    glPopAttrib();
    glEnd();
    show_error("glPopAttrib(inside begin)");
    glBegin(GL_POINTS);
    glPopClientAttrib();
    glEnd();
    show_error("glPopClientAttrib(inside begin)");
    depths("begin_end.pop");
    PF(GL_LINE_WIDTH, 1);
    PI(GL_PACK_ALIGNMENT, 1);
    glPopAttrib();
    glPopClientAttrib();
    show_error("begin_end.pops");
    PF(GL_LINE_WIDTH, 1);
    PI(GL_PACK_ALIGNMENT, 1);
    depths("begin_end.end");
}

static void nested(void)
{
    glColor3f(0.1f, 0.2f, 0.3f);
    glLineWidth(1.5f);
    glDisable(GL_DEPTH_TEST);
    glPushAttrib(GL_CURRENT_BIT);
    glColor3f(0.4f, 0.5f, 0.6f);
    glLineWidth(2.5f);
    glPushAttrib(GL_LINE_BIT | GL_ENABLE_BIT);
    glColor3f(0.7f, 0.8f, 0.9f);
    glLineWidth(3.5f);
    glEnable(GL_DEPTH_TEST);
    glPushAttrib(GL_ALL_ATTRIB_BITS);
    glColor3f(1.0f, 1.0f, 1.0f);
    glLineWidth(4.5f);
    glDisable(GL_DEPTH_TEST);
    SHOW_GET(GL_ATTRIB_STACK_DEPTH, 1);
    tag = "nested.3";
    glPopAttrib();
    PF(GL_CURRENT_COLOR, 4);
    PF(GL_LINE_WIDTH, 1);
    PE(GL_DEPTH_TEST);
    tag = "nested.2";
    glPopAttrib();
    PF(GL_CURRENT_COLOR, 4);
    PF(GL_LINE_WIDTH, 1);
    PE(GL_DEPTH_TEST);
    tag = "nested.1";
    glPopAttrib();
    PF(GL_CURRENT_COLOR, 4);
    PF(GL_LINE_WIDTH, 1);
    PE(GL_DEPTH_TEST);
    tag = "";
    show_error("nested");
    depths("nested.end");
}

static void display_lists(void)
{
    GLuint l = glGenLists(4);
    glLineWidth(1.0f);
    glPixelStorei(GL_PACK_ALIGNMENT, 4);
    glNewList(l, GL_COMPILE);
    glPushAttrib(GL_LINE_BIT);
    glLineWidth(5.0f);
    glPushClientAttrib(GL_CLIENT_PIXEL_STORE_BIT); /* runs now */
    glEndList();
    show_error("lists.compile_push");
    depths("lists.after_compile_push");
    PF(GL_LINE_WIDTH, 1);
    glPixelStorei(GL_PACK_ALIGNMENT, 2);
    glNewList(l + 1, GL_COMPILE);
    glPopAttrib();
    glPopClientAttrib(); /* runs now */
    glEndList();
    show_error("lists.compile_pop");
    depths("lists.after_compile_pop");
    PI(GL_PACK_ALIGNMENT, 1);

    glCallList(l);
    show_error("lists.call_push");
    depths("lists.after_call_push");
    PF(GL_LINE_WIDTH, 1);
    glCallList(l + 1);
    show_error("lists.call_pop");
    depths("lists.after_call_pop");
    PF(GL_LINE_WIDTH, 1);
    glCallList(l + 1);
    show_error("lists.call_pop_empty");

    /* Compile and execute: the push runs now and again when called. */
    glNewList(l + 2, GL_COMPILE_AND_EXECUTE);
    glPushAttrib(GL_POINT_BIT);
    glPointSize(6.0f);
    glEndList();
    depths("lists.compile_and_execute");
    glCallList(l + 2);
    depths("lists.called_again");
    glPopAttrib();
    PF(GL_POINT_SIZE, 1);
    glPopAttrib();
    PF(GL_POINT_SIZE, 1);
    show_error("lists.compile_and_execute.pops");

    /* A list with a pop, called between glBegin and glEnd. */
    glPushAttrib(GL_LINE_BIT);
    glLineWidth(7.0f);
    glBegin(GL_POINTS);
    glCallList(l + 1);
    glEnd();
    show_error("lists.pop_inside_begin");
    depths("lists.pop_inside_begin");
    PF(GL_LINE_WIDTH, 1);
    glPopAttrib();
    PF(GL_LINE_WIDTH, 1);

    /* The list base is restored by GL_LIST_BIT inside a list too. */
    glListBase(5);
    glNewList(l + 3, GL_COMPILE);
    glPushAttrib(GL_LIST_BIT);
    glListBase(9);
    glEndList();
    glCallList(l + 3);
    PI(GL_LIST_BASE, 1);
    glPopAttrib();
    PI(GL_LIST_BASE, 1);
    glListBase(0);
    glDeleteLists(l, 4);
    show_error("lists.end");
    depths("lists.end");
}

/* Colour material across pops: the current colour is restored without
 * being applied to the materials (as in Mesa: the materials are no part of
 * GL_CURRENT_BIT); re-enabling GL_COLOR_MATERIAL applies the current colour,
 * as glEnable does, after GL_CURRENT_BIT has restored it; GL_LIGHTING_BIT
 * restores the materials whatever colour material did meanwhile. */
static void color_material(void)
{
    GLfloat grey[4] = {0.5f, 0.5f, 0.5f, 1.0f};
    glColorMaterial(GL_FRONT, GL_DIFFUSE);
    glMaterialfv(GL_FRONT, GL_DIFFUSE, grey);
    glDisable(GL_COLOR_MATERIAL);
    glColor3f(0.2f, 0.3f, 0.4f);

    glPushAttrib(GL_CURRENT_BIT);
    glEnable(GL_COLOR_MATERIAL);
    glColor3f(0.9f, 0.8f, 0.7f); /* tracked into the front diffuse */
    apply_pending();
    glPopAttrib();
    tag = "cm.current";
    PF(GL_CURRENT_COLOR, 4);
    pmat("front.diffuse", GL_FRONT, GL_DIFFUSE, 4);

    glPushAttrib(GL_ENABLE_BIT);
    glDisable(GL_COLOR_MATERIAL);
    glMaterialfv(GL_FRONT, GL_DIFFUSE, grey);
    glColor3f(0.6f, 0.1f, 0.3f);
    apply_pending();
    glPopAttrib(); /* enables colour material again: the colour reaches the material */
    tag = "cm.enable";
    PE(GL_COLOR_MATERIAL);
    pmat("front.diffuse", GL_FRONT, GL_DIFFUSE, 4);

    glColor3f(0.3f, 0.3f, 0.9f);
    glDisable(GL_COLOR_MATERIAL);
    glMaterialfv(GL_FRONT, GL_DIFFUSE, grey);
    glPushAttrib(GL_CURRENT_BIT | GL_ENABLE_BIT);
    glColor3f(0.6f, 0.1f, 0.3f);
    glEnable(GL_COLOR_MATERIAL);
    glDisable(GL_COLOR_MATERIAL);
    glColor3f(0.1f, 0.1f, 0.1f);
    apply_pending();
    glPopAttrib(); /* colour material stays off */
    tag = "cm.current_enable_off";
    PE(GL_COLOR_MATERIAL);
    PF(GL_CURRENT_COLOR, 4);
    pmat("front.diffuse", GL_FRONT, GL_DIFFUSE, 4);

    glEnable(GL_COLOR_MATERIAL);
    glColor3f(0.3f, 0.3f, 0.9f);
    glPushAttrib(GL_CURRENT_BIT | GL_ENABLE_BIT);
    glDisable(GL_COLOR_MATERIAL);
    glColor3f(0.1f, 0.1f, 0.1f);
    apply_pending();
    glPopAttrib(); /* the restored colour is applied */
    tag = "cm.current_enable_on";
    PE(GL_COLOR_MATERIAL);
    PF(GL_CURRENT_COLOR, 4);
    pmat("front.diffuse", GL_FRONT, GL_DIFFUSE, 4);

    glColor3f(0.3f, 0.3f, 0.9f);
    glPushAttrib(GL_LIGHTING_BIT);
    glDisable(GL_COLOR_MATERIAL);
    glColorMaterial(GL_BACK, GL_AMBIENT);
    glMaterialfv(GL_FRONT_AND_BACK, GL_DIFFUSE, grey);
    glColor3f(0.1f, 0.1f, 0.1f);
    apply_pending();
    glPopAttrib(); /* the materials as they were at the push */
    tag = "cm.lighting";
    PE(GL_COLOR_MATERIAL);
    PI(GL_COLOR_MATERIAL_FACE, 1);
    PI(GL_COLOR_MATERIAL_PARAMETER, 1);
    pmat("front.diffuse", GL_FRONT, GL_DIFFUSE, 4);
    pmat("back.diffuse", GL_BACK, GL_DIFFUSE, 4);
    pmat("back.ambient", GL_BACK, GL_AMBIENT, 4);
    glDisable(GL_COLOR_MATERIAL);
    tag = "";
    show_error("cm.end");
}

/* Without apply_pending(), Mesa keeps values set after the push: the spec
 * restores the colour (0.3 0.3 0.9 1) and the front diffuse colour
 * (0.2 0.4 0.6 1). Both lines are allowed to differ in tests/c_state.rs;
 * tests/analytic.rs checks softgl's. */
static void mesa_pending_values(void)
{
    GLfloat blue[4] = {0.2f, 0.4f, 0.6f, 1.0f}, grey[4] = {0.5f, 0.5f, 0.5f, 1.0f};
    glDisable(GL_DEPTH_TEST);
    glColor3f(0.3f, 0.3f, 0.9f);
    glPushAttrib(GL_CURRENT_BIT | GL_ENABLE_BIT);
    glEnable(GL_DEPTH_TEST);
    glColor3f(0.1f, 0.1f, 0.1f);
    glPopAttrib();
    tag = "pending.current_enable";
    PF(GL_CURRENT_COLOR, 4);
    glMaterialfv(GL_FRONT, GL_DIFFUSE, blue);
    glPushAttrib(GL_LIGHTING_BIT);
    glShadeModel(GL_FLAT);
    glMaterialfv(GL_FRONT, GL_DIFFUSE, grey);
    glPopAttrib();
    tag = "pending.lighting";
    pmat("front.diffuse", GL_FRONT, GL_DIFFUSE, 4);
    tag = "";
    show_error("pending.end");
}

/* A light's position and direction are kept in eye coordinates: a pop does
 * not transform them again by the current modelview matrix. */
static void light_position(void)
{
    GLfloat pos[4] = {1, 2, 3, 1}, dir[3] = {0, 0, -1};
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glTranslatef(1, 0, 0);
    glLightfv(GL_LIGHT2, GL_POSITION, pos);
    glLightfv(GL_LIGHT2, GL_SPOT_DIRECTION, dir);
    glPushAttrib(GL_LIGHTING_BIT);
    glLoadIdentity();
    glRotatef(90, 0, 1, 0);
    glLightfv(GL_LIGHT2, GL_POSITION, pos);
    glLightfv(GL_LIGHT2, GL_SPOT_DIRECTION, dir);
    glPopAttrib();
    tag = "light_position";
    plight("position", GL_LIGHT2, GL_POSITION, 4);
    plight("spot_direction", GL_LIGHT2, GL_SPOT_DIRECTION, 3);
    tag = "";
    glLoadIdentity();
    show_error("light_position.end");
}

static GLfloat buf_a[64], buf_b[64];

static void print_client(void)
{
    GLvoid *p = 0;
    PI(GL_PACK_SWAP_BYTES, 1);
    PI(GL_PACK_LSB_FIRST, 1);
    PI(GL_PACK_ROW_LENGTH, 1);
    PI(GL_PACK_SKIP_ROWS, 1);
    PI(GL_PACK_SKIP_PIXELS, 1);
    PI(GL_PACK_ALIGNMENT, 1);
    PI(GL_PACK_IMAGE_HEIGHT, 1);
    PI(GL_PACK_SKIP_IMAGES, 1);
    PI(GL_UNPACK_SWAP_BYTES, 1);
    PI(GL_UNPACK_LSB_FIRST, 1);
    PI(GL_UNPACK_ROW_LENGTH, 1);
    PI(GL_UNPACK_SKIP_ROWS, 1);
    PI(GL_UNPACK_SKIP_PIXELS, 1);
    PI(GL_UNPACK_ALIGNMENT, 1);
    PI(GL_UNPACK_IMAGE_HEIGHT, 1);
    PI(GL_UNPACK_SKIP_IMAGES, 1);
    PE(GL_VERTEX_ARRAY);
    PE(GL_NORMAL_ARRAY);
    PE(GL_COLOR_ARRAY);
    PE(GL_TEXTURE_COORD_ARRAY);
    PE(GL_EDGE_FLAG_ARRAY);
    PE(GL_INDEX_ARRAY);
    PI(GL_VERTEX_ARRAY_SIZE, 1);
    PI(GL_VERTEX_ARRAY_TYPE, 1);
    PI(GL_VERTEX_ARRAY_STRIDE, 1);
    PI(GL_NORMAL_ARRAY_TYPE, 1);
    PI(GL_NORMAL_ARRAY_STRIDE, 1);
    PI(GL_COLOR_ARRAY_SIZE, 1);
    PI(GL_COLOR_ARRAY_TYPE, 1);
    PI(GL_COLOR_ARRAY_STRIDE, 1);
    PI(GL_TEXTURE_COORD_ARRAY_SIZE, 1);
    PI(GL_TEXTURE_COORD_ARRAY_TYPE, 1);
    PI(GL_TEXTURE_COORD_ARRAY_STRIDE, 1);
    PI(GL_EDGE_FLAG_ARRAY_STRIDE, 1);
    PI(GL_INDEX_ARRAY_TYPE, 1);
    PI(GL_INDEX_ARRAY_STRIDE, 1);
    glGetPointerv(GL_VERTEX_ARRAY_POINTER, &p);
    printf("%s.vertex_pointer %s\n", tag, p == buf_a ? "a" : p == buf_b ? "b" : "other");
    glGetPointerv(GL_COLOR_ARRAY_POINTER, &p);
    printf("%s.color_pointer %s\n", tag, p == buf_a ? "a" : p == buf_b ? "b" : "other");
    glGetPointerv(GL_TEXTURE_COORD_ARRAY_POINTER, &p);
    printf("%s.texcoord_pointer %s\n", tag, p == buf_a ? "a" : p == buf_b ? "b" : "other");
    glGetPointerv(GL_EDGE_FLAG_ARRAY_POINTER, &p);
    printf("%s.edge_flag_pointer %s\n", tag, p == buf_a ? "a" : p == buf_b ? "b" : "other");
    /* never part of a client group */
    PF(GL_LINE_WIDTH, 1);
    show_error("errors");
}

static void set_client(int b)
{
    GLfloat *p = b ? buf_b : buf_a;
    glPixelStorei(GL_PACK_SWAP_BYTES, b);
    glPixelStorei(GL_PACK_LSB_FIRST, !b);
    glPixelStorei(GL_PACK_ROW_LENGTH, b ? 7 : 3);
    glPixelStorei(GL_PACK_SKIP_ROWS, b ? 2 : 1);
    glPixelStorei(GL_PACK_SKIP_PIXELS, b ? 5 : 4);
    glPixelStorei(GL_PACK_ALIGNMENT, b ? 8 : 2);
    glPixelStorei(GL_PACK_IMAGE_HEIGHT, b ? 6 : 0);
    glPixelStorei(GL_PACK_SKIP_IMAGES, b ? 1 : 0);
    glPixelStorei(GL_UNPACK_SWAP_BYTES, !b);
    glPixelStorei(GL_UNPACK_LSB_FIRST, b);
    glPixelStorei(GL_UNPACK_ROW_LENGTH, b ? 11 : 13);
    glPixelStorei(GL_UNPACK_SKIP_ROWS, b ? 3 : 0);
    glPixelStorei(GL_UNPACK_SKIP_PIXELS, b ? 0 : 2);
    glPixelStorei(GL_UNPACK_ALIGNMENT, b ? 1 : 4);
    glPixelStorei(GL_UNPACK_IMAGE_HEIGHT, b ? 0 : 9);
    glPixelStorei(GL_UNPACK_SKIP_IMAGES, b ? 4 : 0);
    if (b) {
        glInterleavedArrays(GL_T2F_C4F_N3F_V3F, 0, p);
        glEnableClientState(GL_EDGE_FLAG_ARRAY);
        glEdgeFlagPointer(0, buf_a);
        glIndexPointer(GL_SHORT, 6, p);
    } else {
        glVertexPointer(2, GL_SHORT, 8, p);
        glEnableClientState(GL_VERTEX_ARRAY);
        glColorPointer(3, GL_UNSIGNED_BYTE, 4, p);
        glDisableClientState(GL_COLOR_ARRAY);
        glNormalPointer(GL_BYTE, 0, p);
        glDisableClientState(GL_NORMAL_ARRAY);
        glTexCoordPointer(1, GL_DOUBLE, 16, p);
        glEnableClientState(GL_TEXTURE_COORD_ARRAY);
        glEdgeFlagPointer(2, buf_b);
        glDisableClientState(GL_EDGE_FLAG_ARRAY);
        glIndexPointer(GL_INT, 0, p);
        glEnableClientState(GL_INDEX_ARRAY);
    }
    glLineWidth(b ? 3.0f : 1.0f);
}

static void check_client(const char *name, GLbitfield mask)
{
    GLint depth;
    set_client(0);
    glPushClientAttrib(mask);
    set_client(1);
    glGetIntegerv(GL_CLIENT_ATTRIB_STACK_DEPTH, &depth);
    printf("%s.depth_after_push %d\n", name, depth);
    glPopClientAttrib();
    glGetIntegerv(GL_CLIENT_ATTRIB_STACK_DEPTH, &depth);
    printf("%s.depth_after_pop %d\n", name, depth);
    tag = name;
    print_client();
    tag = "";
}

/* Server and client stacks are independent: a server push saves no client
 * state and a client pop restores no server state. */
static void independent(void)
{
    glPixelStorei(GL_UNPACK_ALIGNMENT, 4);
    glLineWidth(1.0f);
    glPushAttrib(GL_ALL_ATTRIB_BITS);
    glPushClientAttrib(GL_CLIENT_ALL_ATTRIB_BITS);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 8);
    glLineWidth(6.0f);
    depths("independent.pushed");
    glPopAttrib();
    tag = "independent.server_popped";
    PI(GL_UNPACK_ALIGNMENT, 1);
    PF(GL_LINE_WIDTH, 1);
    glLineWidth(6.0f);
    glPopClientAttrib();
    tag = "independent.client_popped";
    PI(GL_UNPACK_ALIGNMENT, 1);
    PF(GL_LINE_WIDTH, 1);
    tag = "";
    glLineWidth(1.0f);
    show_error("independent.end");
    depths("independent.end");
}

int main(void)
{
    begin_state_test();
    limits();
    begin_end();
    nested();
    display_lists();
    color_material();
    mesa_pending_values();
    light_position();
    independent();

    check_group("GL_CURRENT_BIT", GL_CURRENT_BIT);
    check_group("GL_POINT_BIT", GL_POINT_BIT);
    check_group("GL_LINE_BIT", GL_LINE_BIT);
    check_group("GL_POLYGON_BIT", GL_POLYGON_BIT);
    check_group("GL_POLYGON_STIPPLE_BIT", GL_POLYGON_STIPPLE_BIT);
    check_group("GL_PIXEL_MODE_BIT", GL_PIXEL_MODE_BIT);
    check_group("GL_LIGHTING_BIT", GL_LIGHTING_BIT);
    check_group("GL_FOG_BIT", GL_FOG_BIT);
    check_group("GL_DEPTH_BUFFER_BIT", GL_DEPTH_BUFFER_BIT);
    check_group("GL_ACCUM_BUFFER_BIT", GL_ACCUM_BUFFER_BIT);
    check_group("GL_STENCIL_BUFFER_BIT", GL_STENCIL_BUFFER_BIT);
    check_group("GL_VIEWPORT_BIT", GL_VIEWPORT_BIT);
    check_group("GL_TRANSFORM_BIT", GL_TRANSFORM_BIT);
    check_group("GL_ENABLE_BIT", GL_ENABLE_BIT);
    check_group("GL_COLOR_BUFFER_BIT", GL_COLOR_BUFFER_BIT);
    check_group("GL_HINT_BIT", GL_HINT_BIT);
    check_group("GL_EVAL_BIT", GL_EVAL_BIT);
    check_group("GL_LIST_BIT", GL_LIST_BIT);
    check_group("GL_TEXTURE_BIT", GL_TEXTURE_BIT);
    check_group("GL_SCISSOR_BIT", GL_SCISSOR_BIT);
    check_group("GL_MULTISAMPLE_BIT", GL_MULTISAMPLE_BIT);
    check_group("GL_ALL_ATTRIB_BITS", GL_ALL_ATTRIB_BITS);
    check_group("none", 0);
    check_group("GL_LIGHTING_BIT|GL_VIEWPORT_BIT", GL_LIGHTING_BIT | GL_VIEWPORT_BIT);

    check_client("GL_CLIENT_PIXEL_STORE_BIT", GL_CLIENT_PIXEL_STORE_BIT);
    check_client("GL_CLIENT_VERTEX_ARRAY_BIT", GL_CLIENT_VERTEX_ARRAY_BIT);
    check_client("GL_CLIENT_ALL_ATTRIB_BITS", GL_CLIENT_ALL_ATTRIB_BITS);
    check_client("client_none", 0);
    return end_state_test();
}
