/*
 * scene.h - the drawing shared by the loader programs (glew_vbo.c,
 * glad_vbo.c). It calls the GL 1.4/1.5 functions only by the extension
 * names a loader fetches with GetProcAddress (the loader's header makes each
 * a call through its function pointer): a vertex buffer object, blend
 * equations, a separate blend function, a blend colour, and a multi-draw.
 */
#include <math.h>

struct scene_vertex {
    GLubyte color[4];
    GLfloat pos[2];
};

/* Draws into the current 128 x 128 context. */
static void draw_scene(void)
{
    static const GLenum eqs[4] = {GL_FUNC_ADD, GL_FUNC_REVERSE_SUBTRACT, GL_MIN, GL_MAX};
    struct scene_vertex v[6 * 4];
    GLint first[2] = {0, 12};
    GLsizei count[2] = {6, 9};
    GLuint buf;
    int i, k;
    for (i = 0; i < 24; i++) {
        float a = (float)(i * 2 * 3.14159265358979 / 24);
        v[i].pos[0] = 64.0f + 54.0f * cosf(a) * (i % 3 == 0 ? 0.2f : 1.0f);
        v[i].pos[1] = 64.0f + 54.0f * sinf(a) * (i % 3 == 0 ? 0.2f : 1.0f);
        v[i].color[0] = (GLubyte)(10 * i);
        v[i].color[1] = (GLubyte)(250 - 10 * i);
        v[i].color[2] = (GLubyte)(i % 2 ? 220 : 40);
        v[i].color[3] = (GLubyte)(100 + 6 * i);
    }
    glViewport(0, 0, 128, 128);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(0, 128, 0, 128, -1, 1);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glClearColor(0.3f, 0.4f, 0.5f, 0.6f);
    glClear(GL_COLOR_BUFFER_BIT);

    /* Four quadrant backgrounds, one per blend equation. */
    glBegin(GL_QUADS);
    for (k = 0; k < 4; k++) {
        float x = (float)(64 * (k % 2)), y = (float)(64 * (k / 2));
        glColor4f(0.2f + 0.2f * k, 0.8f - 0.15f * k, 0.5f, 0.5f);
        glVertex2f(x, y);
        glVertex2f(x + 64, y);
        glColor4f(0.9f, 0.1f * k, 0.3f, 0.9f);
        glVertex2f(x + 64, y + 64);
        glVertex2f(x, y + 64);
    }
    glEnd();

    glGenBuffersARB(1, &buf);
    glBindBufferARB(GL_ARRAY_BUFFER_ARB, buf);
    glBufferDataARB(GL_ARRAY_BUFFER_ARB, sizeof v, v, GL_STATIC_DRAW_ARB);
    glColorPointer(4, GL_UNSIGNED_BYTE, sizeof v[0], (const void *)0);
    glVertexPointer(2, GL_FLOAT, sizeof v[0], (const void *)4);
    glEnableClientState(GL_COLOR_ARRAY);
    glEnableClientState(GL_VERTEX_ARRAY);

    glEnable(GL_BLEND);
    glEnable(GL_SCISSOR_TEST);
    glBlendColorEXT(0.25f, 0.5f, 0.75f, 0.5f);
    for (k = 0; k < 4; k++) {
        glScissor(64 * (k % 2), 64 * (k / 2), 64, 64);
        glBlendEquationEXT(eqs[k]);
        if (k == 0)
            glBlendFuncSeparateEXT(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA, GL_CONSTANT_ALPHA_EXT, GL_ZERO);
        else
            glBlendFuncSeparateEXT(GL_ONE, GL_CONSTANT_COLOR_EXT, GL_ONE, GL_ONE);
        glDrawArrays(GL_TRIANGLES, 0, 12);
        glMultiDrawArraysEXT(GL_TRIANGLE_FAN, first, count, 2);
    }
    glDisable(GL_SCISSOR_TEST);
    glDisable(GL_BLEND);
    glDisableClientState(GL_COLOR_ARRAY);
    glDisableClientState(GL_VERTEX_ARRAY);
    glBindBufferARB(GL_ARRAY_BUFFER_ARB, 0);
    glDeleteBuffersARB(1, &buf);
    glFinish();
}

/* Writes the 128 x 128 RGBA buffer `pixels` (bottom row first) as a PAM. */
static int write_pam(const char *path, const GLubyte *pixels)
{
    FILE *f = fopen(path, "wb");
    int y;
    if (!f)
        return 0;
    fprintf(f, "P7\nWIDTH 128\nHEIGHT 128\nDEPTH 4\nMAXVAL 255\nTUPLTYPE RGB_ALPHA\nENDHDR\n");
    for (y = 127; y >= 0; y--)
        fwrite(pixels + (size_t)y * 128 * 4, 4, 128, f);
    return fclose(f) == 0;
}

/* Prints "flag NAME LOADER REPORTED": what the loader says about a version
 * or extension, and what GL_VERSION / GL_EXTENSIONS say. */
static void show_flag(const char *name, int loader)
{
    const char *version = (const char *)glGetString(GL_VERSION);
    const char *exts = (const char *)glGetString(GL_EXTENSIONS);
    int reported, major = 0, minor = 0;
    if (strncmp(name, "GL_VERSION_", 11) == 0) {
        int want_major = name[11] - '0', want_minor = name[13] - '0';
        sscanf(version, "%d.%d", &major, &minor);
        reported = major > want_major || (major == want_major && minor >= want_minor);
    } else {
        size_t n = strlen(name);
        const char *p = exts;
        reported = 0;
        while ((p = strstr(p, name)) != NULL) {
            if ((p == exts || p[-1] == ' ') && (p[n] == ' ' || p[n] == '\0'))
                reported = 1;
            p += n;
        }
    }
    printf("flag %s %d %d\n", name, loader != 0, reported);
}
