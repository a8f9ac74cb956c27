/* The raster position and glBitmap: prints the GL_CURRENT_RASTER_* state
 * after glRasterPos (every form), glWindowPos, lighting, the texture matrix,
 * clipping and bitmap moves, with the errors raised; then draws bitmaps
 * under different unpack modes, depth tests, masks, the scissor and at the
 * window's edges, and writes the image to argv[1].
 *
 * glWindowPos is OpenGL 1.4: it comes from glext.h with GL_GLEXT_PROTOTYPES.
 */
#define GL_GLEXT_PROTOTYPES 1
#include "../common.h"
#include <GL/glext.h>

#define W 96
#define H 64

static void show_raster(const char *what)
{
    printf("== %s\n", what);
    show_get("GL_CURRENT_RASTER_POSITION", GL_CURRENT_RASTER_POSITION, 4);
    show_get("GL_CURRENT_RASTER_POSITION_VALID", GL_CURRENT_RASTER_POSITION_VALID, 1);
    show_get_approx("GL_CURRENT_RASTER_COLOR", GL_CURRENT_RASTER_COLOR, 4);
    show_get_approx("GL_CURRENT_RASTER_DISTANCE", GL_CURRENT_RASTER_DISTANCE, 1);
    show_get_approx("GL_CURRENT_RASTER_TEXTURE_COORDS", GL_CURRENT_RASTER_TEXTURE_COORDS, 4);
    show_error("error");
}

/* An 8x8 arrow, bottom row first, and a 12x5 pattern with rows of 2 bytes. */
static const GLubyte arrow[8] = {0x18, 0x18, 0x18, 0x18, 0xff, 0x7e, 0x3c, 0x18};
static const GLubyte wide[5 * 4] = {0xf0, 0x0f, 0, 0, 0xaa, 0xa5, 0, 0, 0xff, 0xf0, 0, 0, 0x81, 0x80, 0, 0,
                                    0x0f, 0xf0, 0, 0};

int main(int argc, char **argv)
{
    static const GLint iv[4] = {3, 4, 0, 1};
    static const GLshort sv[4] = {5, 6, 0, 1};
    static const GLdouble dv[4] = {7.5, 8.25, 0.5, 1.0};
    static const GLfloat fv[4] = {9.0f, 10.0f, -0.5f, 2.0f};
    GLfloat light_pos[4] = {0, 0, 1, 0};
    GLfloat red[4] = {0.8f, 0.2f, 0.1f, 1.0f};

    begin_test(argc, argv, W, H);
    show_raster("default");
    pixel_projection(W, H);

    glColor3f(0.25f, 0.5f, 0.75f);
    glTexCoord4f(0.5f, 0.25f, 0.125f, 1.0f);
    glRasterPos2i(10, 20);
    show_raster("glRasterPos2i(10, 20)");
    glRasterPos3f(10.5f, 20.25f, 0.5f);
    show_raster("glRasterPos3f(10.5, 20.25, 0.5)");
    glRasterPos4f(20.0f, 10.0f, 0.0f, 2.0f);
    show_raster("glRasterPos4f(20, 10, 0, 2)");
    glRasterPos2s(1, 2);
    show_raster("glRasterPos2s(1, 2)");
    glRasterPos3d(1.5, 2.5, -0.25);
    show_raster("glRasterPos3d(1.5, 2.5, -0.25)");
    glRasterPos4iv(iv);
    show_raster("glRasterPos4iv(3, 4, 0, 1)");
    glRasterPos2sv(sv);
    show_raster("glRasterPos2sv(5, 6)");
    glRasterPos3dv(dv);
    show_raster("glRasterPos3dv(7.5, 8.25, 0.5)");
    glRasterPos4fv(fv);
    show_raster("glRasterPos4fv(9, 10, -0.5, 2)");

    /* Clipped: invalid; the other values stay; bitmaps neither draw nor move. */
    glRasterPos2i(200, 10);
    show_raster("glRasterPos2i(200, 10) outside");
    glBitmap(0, 0, 0, 0, 5, 5, NULL);
    show_raster("glBitmap move while invalid");
    glRasterPos3f(10, 10, 1.5f);
    show_raster("glRasterPos3f(10, 10, 1.5) beyond the far plane");

    /* Moves by glBitmap: the position may leave the window and stay valid. */
    glRasterPos2i(4, 4);
    glBitmap(0, 0, 0, 0, -10.5f, 2.25f, NULL);
    show_raster("glBitmap(0, 0, 0, 0, -10.5, 2.25) from (4, 4)");
    glBitmap(-1, 2, 0, 0, 1, 1, arrow);
    show_raster("glBitmap(-1, ...)");
    glBegin(GL_POINTS);
    glBitmap(0, 0, 0, 0, 1, 1, NULL);
    glRasterPos2i(1, 1);
    glEnd();
    show_raster("glBitmap and glRasterPos inside glBegin/glEnd");

    /* The viewport and depth range map the position; glWindowPos ignores
     * the matrices but not the depth range. */
    glViewport(8, 4, 48, 32);
    glDepthRange(0.25, 0.75);
    glRasterPos3f(48, 32, 0.5f);
    show_raster("glRasterPos3f(48, 32, 0.5) in viewport (8, 4, 48, 32), depth range 0.25..0.75");
    glWindowPos2i(3, 7);
    show_raster("glWindowPos2i(3, 7)");
    glWindowPos3f(-5.5f, 100.25f, 0.5f);
    show_raster("glWindowPos3f(-5.5, 100.25, 0.5)");
    glWindowPos3d(1, 2, 7);
    show_raster("glWindowPos3d(1, 2, 7): z clamped");
    glWindowPos2sv(sv);
    show_raster("glWindowPos2sv(5, 6)");
    glViewport(0, 0, W, H);
    glDepthRange(0, 1);

    /* The texture matrix transforms the raster texture coordinates. */
    glMatrixMode(GL_TEXTURE);
    glScalef(2, 4, 1);
    glMatrixMode(GL_MODELVIEW);
    glRasterPos2i(1, 1);
    show_raster("texture matrix scale(2, 4, 1)");
    glMatrixMode(GL_TEXTURE);
    glLoadIdentity();
    glMatrixMode(GL_MODELVIEW);

    /* Distance: from the eye to the modelview-transformed position. */
    glPushMatrix();
    glTranslatef(3, 4, -12);
    glRasterPos2i(0, 0);
    glPopMatrix();
    show_raster("distance after translate(3, 4, -12)");

    /* Lighting colours the raster position. */
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glLightfv(GL_LIGHT0, GL_POSITION, light_pos);
    glMaterialfv(GL_FRONT, GL_DIFFUSE, red);
    glNormal3f(0, 0.6f, 0.8f);
    glRasterPos2i(30, 30);
    show_raster("lit: diffuse (0.8, 0.2, 0.1), normal (0, 0.6, 0.8)");
    glDisable(GL_LIGHTING);

    /* ---- drawing ---- */
    glClearColor(0.1f, 0.1f, 0.1f, 1);
    glClearDepth(1.0);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);

    /* Plain, with origins and a fractional position. */
    glColor3f(1, 1, 0);
    glRasterPos2i(2, 2);
    glBitmap(8, 8, 0, 0, 10, 0, arrow);
    glBitmap(8, 8, 2, 3, 10, 0.5f, arrow);
    glRasterPos2f(30.5f, 2.75f);
    glBitmap(8, 8, 0.5f, 0, 0, 0, arrow);
    /* The colour is the raster position's, not the current one. */
    glColor3f(0, 1, 1);
    glBitmap(8, 8, -12, 0, 0, 0, arrow);
    glRasterPos2i(56, 2);
    glBitmap(8, 8, 0, 0, 0, 0, arrow);

    /* Unpack modes: alignment 4, row length, skips, LSB first. */
    glColor3f(1, 0.5f, 0);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 4);
    glRasterPos2i(2, 14);
    glBitmap(12, 5, 0, 0, 14, 0, wide);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    glPixelStorei(GL_UNPACK_ROW_LENGTH, 32);
    glBitmap(12, 5, 0, 0, 14, 0, wide);
    glPixelStorei(GL_UNPACK_ROW_LENGTH, 0);
    glPixelStorei(GL_UNPACK_SKIP_PIXELS, 3);
    glPixelStorei(GL_UNPACK_SKIP_ROWS, 1);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 4);
    glBitmap(9, 4, 0, 0, 14, 0, wide);
    glPixelStorei(GL_UNPACK_SKIP_PIXELS, 0);
    glPixelStorei(GL_UNPACK_SKIP_ROWS, 0);
    glPixelStorei(GL_UNPACK_LSB_FIRST, GL_TRUE);
    glBitmap(12, 5, 0, 0, 14, 0, wide);
    glPixelStorei(GL_UNPACK_LSB_FIRST, GL_FALSE);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);

    /* Depth: bitmaps are tested and write depth at the raster z (the
     * projection maps object z to window depth 0.5 - z/2; the quad is at
     * depth 0.5). */
    glEnable(GL_DEPTH_TEST);
    glColor3f(0.2f, 0.2f, 1);
    glBegin(GL_QUADS);
    glVertex3f(2, 24, 0);
    glVertex3f(40, 24, 0);
    glVertex3f(40, 34, 0);
    glVertex3f(2, 34, 0);
    glEnd();
    glColor3f(1, 0, 0);
    glRasterPos3f(4, 25, 0.5f); /* depth 0.25, in front of the quad: drawn */
    glBitmap(8, 8, 0, 0, 10, 0, arrow);
    glRasterPos3f(14, 25, -0.5f); /* depth 0.75, behind: hidden */
    glBitmap(8, 8, 0, 0, 10, 0, arrow);
    glDepthMask(GL_FALSE);
    glColor3f(1, 1, 0);
    glRasterPos3f(24, 25, 0.8f); /* depth 0.1: drawn, depth not written */
    glBitmap(8, 8, 0, 0, 0, 0, arrow);
    glColor3f(0, 1, 0);
    glRasterPos3f(26, 25, 0.6f); /* depth 0.2: drawn over the previous one */
    glBitmap(8, 8, 0, 0, 0, 0, arrow);
    glDepthMask(GL_TRUE);
    glColor3f(1, 1, 1);
    glRasterPos3f(30, 25, 0.7f); /* depth 0.15: passes, as nothing wrote 0.1 */
    glBitmap(8, 8, 0, 0, 0, 0, arrow);
    /* Mesa (st) keeps bitmaps in a cache that later state changes do not
     * flush: without this, its last bitmap would be drawn with the depth
     * test and colour mask set below (docs/shapes.md). */
    if (!getenv("RASTER_NO_FLUSH"))
        glFlush();
    glDisable(GL_DEPTH_TEST);

    /* Colour mask and scissor. */
    glColorMask(GL_TRUE, GL_FALSE, GL_TRUE, GL_TRUE);
    glColor3f(1, 1, 1);
    glRasterPos2i(44, 24);
    glBitmap(8, 8, 0, 0, 0, 0, arrow);
    glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
    glEnable(GL_SCISSOR_TEST);
    glScissor(56, 24, 5, 5);
    glRasterPos2i(54, 24);
    glBitmap(8, 8, 0, 0, 0, 0, arrow);
    glDisable(GL_SCISSOR_TEST);

    /* Edges: partly outside the window, and drawn from a position moved
     * outside by a bitmap (still valid). */
    glColor3f(1, 0, 1);
    glRasterPos2i(92, 40);
    glBitmap(8, 8, 0, 0, 0, 0, arrow);
    glRasterPos2i(0, 40);
    glBitmap(0, 0, 0, 0, -4, 0, NULL);
    glBitmap(8, 8, 0, 0, 0, 0, arrow);
    glRasterPos2i(10, 60);
    glBitmap(8, 8, 0, 0, 0, 0, arrow);

    /* Positions just below an integer. */
    glColor3f(1, 1, 1);
    glWindowPos2f(19.99995f, 40.0f);
    glBitmap(8, 8, 0, 0, 0, 0, arrow);
    glWindowPos2f(29.9995f, 40.0f);
    glBitmap(8, 8, 0, 0, 0, 0, arrow);
    glWindowPos2f(40.0f, 39.99999f);
    glBitmap(8, 8, 0, 0, 0, 0, arrow);

    /* Display lists: the bitmap is copied when the list is compiled (later
     * changes to the caller's bytes and to the unpack modes do not show);
     * glRasterPos and glWindowPos are recorded too. */
    {
        GLubyte bits[8];
        GLuint list = glGenLists(1);
        memcpy(bits, arrow, sizeof bits);
        glNewList(list, GL_COMPILE);
        glWindowPos2i(70, 4);
        glBitmap(8, 8, 0, 0, 9, 0, bits);
        glRasterPos2i(88, 4);
        glBitmap(8, 8, 0, 0, 0, 0, bits);
        glEndList();
        memset(bits, 0xff, sizeof bits);
        glPixelStorei(GL_UNPACK_LSB_FIRST, GL_TRUE);
        glColor3f(0.5f, 1, 0.5f);
        glCallList(list);
        glPixelStorei(GL_UNPACK_LSB_FIRST, GL_FALSE);
        glDeleteLists(list, 1);
    }

    /* Lit raster colour, with the viewport mapping. */
    glEnable(GL_LIGHTING);
    glRasterPos2i(56, 40);
    glBitmap(8, 8, 0, 0, 0, 0, arrow);
    glDisable(GL_LIGHTING);

    return end_test();
}
