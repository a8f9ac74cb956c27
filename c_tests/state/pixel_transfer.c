/* Pixel transfer state: glPixelTransfer, glPixelZoom and glPixelMap with
 * their glGet values and glGetPixelMap in every form, GL_PIXEL_MODE_BIT on
 * the attribute stack, the commands compiled into a display list, the
 * errors of glPixelMap, glPixelTransfer, glDrawPixels and glCopyPixels,
 * and glReadPixels through scale, bias and the colour maps. */
#include "../common.h"

static const GLenum transfer_names[] = {GL_MAP_COLOR,  GL_MAP_STENCIL,  GL_INDEX_SHIFT, GL_INDEX_OFFSET,
                                        GL_RED_SCALE,  GL_GREEN_SCALE,  GL_BLUE_SCALE,  GL_ALPHA_SCALE,
                                        GL_RED_BIAS,   GL_GREEN_BIAS,   GL_BLUE_BIAS,   GL_ALPHA_BIAS,
                                        GL_DEPTH_SCALE, GL_DEPTH_BIAS,  GL_ZOOM_X,      GL_ZOOM_Y};

static void show_all(const char *when)
{
    unsigned i;
    char name[64];
    for (i = 0; i < sizeof transfer_names / sizeof transfer_names[0]; i++) {
        sprintf(name, "%s.0x%04x", when, transfer_names[i]);
        show_get(name, transfer_names[i], 1);
    }
    for (i = 0; i < 10; i++) {
        sprintf(name, "%s.size.0x%04x", when, GL_PIXEL_MAP_I_TO_I_SIZE + i);
        show_get(name, GL_PIXEL_MAP_I_TO_I_SIZE + i, 1);
    }
}

static void show_map(const char *name, GLenum map, int n, int as_index)
{
    GLfloat fv[16];
    GLuint uv[16];
    GLushort sv[16];
    int i;
    glGetPixelMapfv(map, fv);
    printf("%s.fv", name);
    for (i = 0; i < n; i++)
        print_float(fv[i]);
    printf("\n");
    /* Mesa returns the float bits for an index map's glGetPixelMapuiv. */
    if (!as_index) {
        glGetPixelMapuiv(map, uv);
        printf("%s.uiv", name);
        for (i = 0; i < n; i++)
            printf(" %u", uv[i]);
        printf("\n");
    }
    glGetPixelMapusv(map, sv);
    printf("%s.usv", name);
    for (i = 0; i < n; i++)
        printf(" %u", sv[i]);
    printf("\n");
    show_error(name);
}

static void read_back(const char *name, GLenum format, GLenum type)
{
    GLfloat f[8];
    GLubyte b[8];
    int i;
    if (type == GL_FLOAT) {
        glReadPixels(2, 2, 2, 1, format, type, f);
        printf("%s", name);
        for (i = 0; i < (format == GL_RGBA ? 8 : 2); i++)
            print_approx(f[i]);
    } else {
        glReadPixels(2, 2, 2, 1, format, type, b);
        printf("%s", name);
        for (i = 0; i < (format == GL_RGBA ? 8 : 2); i++)
            printf(" %d", b[i]);
    }
    printf("\n");
    show_error(name);
}

int main(void)
{
    GLfloat fvals[8] = {1.4f, 2.6f, -3.5f, 300.7f, 0.5f, -1.0f, 2.0f, 0.25f};
    GLuint uvals[4] = {0xffffffffu, 0x80000000u, 0, 12345678u};
    GLushort svals[4] = {65535, 300, 0, 32768};
    GLfloat ramp[4] = {0.0f, 0.2f, 0.6f, 1.0f};
    GLfloat one[2] = {1, 1};
    GLubyte px[64];
    GLuint list;
    begin_state_test();
    SHOW_GET(GL_MAX_PIXEL_MAP_TABLE, 1);
    show_all("default");
    show_map("default.I_TO_I", GL_PIXEL_MAP_I_TO_I, 1, 1);
    show_map("default.R_TO_R", GL_PIXEL_MAP_R_TO_R, 1, 0);

    glPixelTransferi(GL_MAP_COLOR, 1);
    glPixelTransferf(GL_MAP_STENCIL, 0.5f);
    glPixelTransferf(GL_INDEX_SHIFT, 2.7f);
    glPixelTransferf(GL_INDEX_OFFSET, -2.5f);
    glPixelTransferi(GL_RED_SCALE, 3);
    glPixelTransferf(GL_GREEN_SCALE, -0.5f);
    glPixelTransferf(GL_BLUE_SCALE, 0.25f);
    glPixelTransferf(GL_ALPHA_SCALE, 2);
    glPixelTransferf(GL_RED_BIAS, 0.6f);
    glPixelTransferf(GL_GREEN_BIAS, -1);
    glPixelTransferf(GL_BLUE_BIAS, 0.125f);
    glPixelTransferf(GL_ALPHA_BIAS, 4);
    glPixelTransferf(GL_DEPTH_SCALE, 0.5f);
    glPixelTransferf(GL_DEPTH_BIAS, 0.25f);
    glPixelZoom(-2.5f, 0.5f);
    show_error("set");
    show_all("set");

    /* GL_PIXEL_MODE_BIT saves and restores all of it, but not the maps. */
    glPushAttrib(GL_PIXEL_MODE_BIT);
    glPixelTransferi(GL_MAP_COLOR, 0);
    glPixelTransferi(GL_INDEX_SHIFT, -3);
    glPixelTransferf(GL_RED_SCALE, 1);
    glPixelTransferf(GL_DEPTH_BIAS, 0);
    glPixelZoom(1, 1);
    glPixelMapfv(GL_PIXEL_MAP_R_TO_R, 2, one);
    glPopAttrib();
    show_error("pop");
    show_all("popped");
    show_map("popped.R_TO_R", GL_PIXEL_MAP_R_TO_R, 2, 0);

    /* Maps in each form. */
    glPixelMapfv(GL_PIXEL_MAP_I_TO_I, 4, fvals);
    show_map("I_TO_I.fv", GL_PIXEL_MAP_I_TO_I, 4, 1);
    glPixelMapfv(GL_PIXEL_MAP_S_TO_S, 4, fvals);
    show_map("S_TO_S.fv", GL_PIXEL_MAP_S_TO_S, 4, 1);
    glPixelMapfv(GL_PIXEL_MAP_R_TO_R, 8, fvals);
    show_map("R_TO_R.fv", GL_PIXEL_MAP_R_TO_R, 8, 0);
    glPixelMapuiv(GL_PIXEL_MAP_I_TO_G, 4, uvals);
    show_map("I_TO_G.uiv", GL_PIXEL_MAP_I_TO_G, 4, 0);
    glPixelMapuiv(GL_PIXEL_MAP_I_TO_I, 4, uvals);
    show_map("I_TO_I.uiv", GL_PIXEL_MAP_I_TO_I, 4, 1);
    glPixelMapusv(GL_PIXEL_MAP_B_TO_B, 4, svals);
    show_map("B_TO_B.usv", GL_PIXEL_MAP_B_TO_B, 4, 0);
    glPixelMapusv(GL_PIXEL_MAP_S_TO_S, 4, svals);
    show_map("S_TO_S.usv", GL_PIXEL_MAP_S_TO_S, 4, 1);
    glPixelMapfv(GL_PIXEL_MAP_I_TO_I, 3, fvals);
    show_error("I_TO_I.size3");
    SHOW_GET(GL_PIXEL_MAP_I_TO_I_SIZE, 1);

    /* Errors: nothing changes. */
    glPixelMapfv(GL_PIXEL_MAP_S_TO_S, 3, fvals);
    show_error("glPixelMapfv(S_TO_S, 3)");
    glPixelMapfv(GL_PIXEL_MAP_I_TO_A, 6, fvals);
    show_error("glPixelMapfv(I_TO_A, 6)");
    glPixelMapfv(GL_PIXEL_MAP_R_TO_R, 0, fvals);
    show_error("glPixelMapfv(R_TO_R, 0)");
    glPixelMapfv(GL_PIXEL_MAP_R_TO_R, 257, fvals);
    show_error("glPixelMapfv(R_TO_R, 257)");
    glPixelMapfv(GL_PIXEL_MAP_R_TO_R, -1, fvals);
    show_error("glPixelMapfv(R_TO_R, -1)");
    glPixelMapfv(GL_RED_SCALE, 2, fvals);
    show_error("glPixelMapfv(bad map)");
    glGetPixelMapfv(GL_RED_SCALE, fvals);
    show_error("glGetPixelMapfv(bad map)");
    SHOW_GET(GL_PIXEL_MAP_S_TO_S_SIZE, 1);
    glPixelTransferf(GL_ZOOM_X, 2);
    show_error("glPixelTransferf(GL_ZOOM_X)");
    glPixelTransferi(GL_TEXTURE_2D, 1);
    show_error("glPixelTransferi(bad)");
    glDrawPixels(-1, 1, GL_RGBA, GL_UNSIGNED_BYTE, px);
    show_error("glDrawPixels(-1)");
    glDrawPixels(1, 1, GL_TEXTURE_2D, GL_UNSIGNED_BYTE, px);
    show_error("glDrawPixels(bad format)");
    glDrawPixels(1, 1, GL_RGBA, GL_TEXTURE_2D, px);
    show_error("glDrawPixels(bad type)");
    glDrawPixels(1, 1, GL_RGB, GL_UNSIGNED_SHORT_4_4_4_4, px);
    show_error("glDrawPixels(RGB, 4_4_4_4)");
    glDrawPixels(1, 1, GL_BGRA, GL_UNSIGNED_SHORT_5_6_5, px);
    show_error("glDrawPixels(BGRA, 5_6_5)");
    glDrawPixels(1, 1, GL_RGBA, GL_BITMAP, px);
    show_error("glDrawPixels(RGBA, BITMAP)");
    glDrawPixels(1, 1, GL_STENCIL_INDEX, GL_UNSIGNED_BYTE, px);
    show_error("glDrawPixels(STENCIL_INDEX, no stencil)");
    glDrawPixels(1, 1, GL_DEPTH_COMPONENT, GL_BITMAP, px);
    show_error("glDrawPixels(DEPTH, BITMAP)");
    glCopyPixels(0, 0, 1, 1, GL_RGBA);
    show_error("glCopyPixels(bad type)");
    glCopyPixels(0, 0, -1, 1, GL_COLOR);
    show_error("glCopyPixels(-1)");
    glCopyPixels(0, 0, 1, 1, GL_STENCIL);
    show_error("glCopyPixels(STENCIL, no stencil)");
    glReadPixels(0, 0, 1, 1, GL_COLOR_INDEX, GL_UNSIGNED_BYTE, px);
    show_error("glReadPixels(COLOR_INDEX)");
    glBegin(GL_POINTS);
    glPixelZoom(2, 2);
    glEnd();
    show_error("glPixelZoom(inside begin)");
    SHOW_GET(GL_ZOOM_X, 1);

    /* In a display list: executed when called, not when compiled. */
    list = glGenLists(1);
    glNewList(list, GL_COMPILE);
    glPixelZoom(3, 4);
    glPixelTransferf(GL_RED_BIAS, 0.75f);
    glEndList();
    SHOW_GET(GL_ZOOM_Y, 1);
    glCallList(list);
    SHOW_GET(GL_ZOOM_Y, 1);
    SHOW_GET(GL_RED_BIAS, 1);

    /* glReadPixels through pixel transfer. */
    glPixelTransferi(GL_MAP_COLOR, 0);
    glPixelTransferf(GL_RED_SCALE, 1);
    glPixelTransferf(GL_GREEN_SCALE, 1);
    glPixelTransferf(GL_BLUE_SCALE, 1);
    glPixelTransferf(GL_ALPHA_SCALE, 1);
    glPixelTransferf(GL_RED_BIAS, 0);
    glPixelTransferf(GL_GREEN_BIAS, 0);
    glPixelTransferf(GL_BLUE_BIAS, 0);
    glPixelTransferf(GL_ALPHA_BIAS, 0);
    glPixelTransferf(GL_DEPTH_SCALE, 1);
    glPixelTransferf(GL_DEPTH_BIAS, 0);
    /* glTexImage2D goes through pixel transfer; glGetTexImage does not. */
    {
        GLubyte tex[8] = {200, 100, 50, 255, 10, 20, 30, 40};
        GLubyte out[8];
        GLuint name;
        int i;
        glGenTextures(1, &name);
        glBindTexture(GL_TEXTURE_2D, name);
        glPixelTransferf(GL_RED_SCALE, 0.5f);
        glPixelTransferf(GL_ALPHA_BIAS, -0.25f);
        glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 2, 1, 0, GL_RGBA, GL_UNSIGNED_BYTE, tex);
        glGetTexImage(GL_TEXTURE_2D, 0, GL_RGBA, GL_UNSIGNED_BYTE, out);
        printf("teximage.transfer");
        for (i = 0; i < 8; i++)
            printf(" %d", out[i]);
        printf("\n");
        show_error("teximage.transfer");
        glPixelTransferf(GL_RED_SCALE, 1);
        glPixelTransferf(GL_ALPHA_BIAS, 0);
        glDeleteTextures(1, &name);
    }
    glMatrixMode(GL_PROJECTION);
    glOrtho(0, 16, 0, 16, -1, 1);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glEnable(GL_DEPTH_TEST);
    glBegin(GL_POINTS);
    glColor4ub(200, 100, 50, 25);
    glVertex3f(2.5f, 2.5f, 0.5f);
    glColor4ub(10, 250, 128, 255);
    glVertex3f(3.5f, 2.5f, -0.25f);
    glEnd();
    read_back("read.plain.ub", GL_RGBA, GL_UNSIGNED_BYTE);
    read_back("read.plain.f", GL_RGBA, GL_FLOAT);
    glPixelTransferf(GL_RED_SCALE, 0.5f);
    glPixelTransferf(GL_GREEN_BIAS, 0.25f);
    glPixelTransferf(GL_ALPHA_SCALE, 2);
    read_back("read.scale.ub", GL_RGBA, GL_UNSIGNED_BYTE);
    /* Floats within [0, 1]: Mesa leaves GL_FLOAT results of pixel transfer
     * unclamped, where the GL 1.5 spec clamps them (softgl does). */
    glPixelTransferf(GL_GREEN_BIAS, -0.25f);
    glPixelTransferf(GL_ALPHA_SCALE, 0.5f);
    read_back("read.scale.f", GL_RGBA, GL_FLOAT);
    glPixelTransferf(GL_RED_SCALE, 1);
    glPixelTransferf(GL_GREEN_BIAS, 0);
    glPixelTransferf(GL_ALPHA_SCALE, 1);
    glPixelMapfv(GL_PIXEL_MAP_R_TO_R, 4, ramp);
    glPixelMapfv(GL_PIXEL_MAP_G_TO_G, 2, one);
    glPixelMapfv(GL_PIXEL_MAP_B_TO_B, 4, ramp);
    glPixelMapfv(GL_PIXEL_MAP_A_TO_A, 2, one);
    glPixelTransferi(GL_MAP_COLOR, 1);
    read_back("read.map.ub", GL_RGBA, GL_UNSIGNED_BYTE);
    glPixelTransferi(GL_MAP_COLOR, 0);
    read_back("read.depth.plain", GL_DEPTH_COMPONENT, GL_FLOAT);
    glPixelTransferf(GL_DEPTH_SCALE, 0.5f);
    glPixelTransferf(GL_DEPTH_BIAS, 0.125f);
    read_back("read.depth.scaled", GL_DEPTH_COMPONENT, GL_FLOAT);
    return end_state_test();
}
