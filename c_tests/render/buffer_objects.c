/* GL 1.5 buffer objects and the GL 1.4 draw and blend calls. Four cells:
 * bottom left, a colour-and-position array in a buffer object (interleaved,
 * offsets as pointers) drawn with glDrawArrays; bottom right, the same
 * vertices drawn with glDrawElements from an element buffer (an offset into
 * it); top left, glMultiDrawArrays and glMultiDrawElements; top right, a
 * display list compiled from the buffer before the buffer is rewritten
 * through glMapBuffer (the list keeps the old values), then the rewritten
 * buffer drawn over it with glBlendFuncSeparate. Alpha is compared. */
#define GL_GLEXT_PROTOTYPES 1
#include "../common.h"

struct vertex {
    GLubyte color[4];
    GLfloat pos[2];
};

/* A ring of 8 triangles around (0, 0), radius 1. */
static void ring(struct vertex *v)
{
    int i;
    for (i = 0; i < 8; i++) {
        float a0 = (float)(i * M_PI / 4), a1 = (float)((i + 1) * M_PI / 4);
        struct vertex *t = v + 3 * i;
        t[0].pos[0] = 0.0f, t[0].pos[1] = 0.0f;
        t[1].pos[0] = cosf(a0), t[1].pos[1] = sinf(a0);
        t[2].pos[0] = cosf(a1), t[2].pos[1] = sinf(a1);
        t[0].color[0] = 255, t[0].color[1] = 255, t[0].color[2] = 255, t[0].color[3] = 255;
        t[1].color[0] = (GLubyte)(30 * i), t[1].color[1] = 200, t[1].color[2] = (GLubyte)(250 - 30 * i);
        t[1].color[3] = 160;
        t[2].color[0] = 200, t[2].color[1] = (GLubyte)(30 * i), t[2].color[2] = 90, t[2].color[3] = 96;
    }
}

static void cell(float x, float y)
{
    glLoadIdentity();
    glTranslatef(x, y, 0.0f);
    glScalef(28.0f, 28.0f, 1.0f);
}

int main(int argc, char **argv)
{
    struct vertex v[24];
    GLushort idx[24];
    GLuint buf[2], list;
    GLint first[2] = {0, 12};
    GLsizei count[2] = {9, 6};
    const void *offsets[2] = {(const void *)0, (const void *)(12 * sizeof(GLushort))};
    struct vertex *map;
    int i;
    begin_test(argc, argv, 128, 128);
    glClearColor(0.1f, 0.2f, 0.3f, 0.5f);
    glClear(GL_COLOR_BUFFER_BIT);
    pixel_projection(128, 128);
    glMatrixMode(GL_MODELVIEW);

    ring(v);
    for (i = 0; i < 24; i++)
        idx[i] = (GLushort)(23 - i);
    glGenBuffers(2, buf);
    glBindBuffer(GL_ARRAY_BUFFER, buf[0]);
    glBufferData(GL_ARRAY_BUFFER, sizeof v, NULL, GL_STATIC_DRAW);
    glBufferSubData(GL_ARRAY_BUFFER, 0, sizeof v, v);
    glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, buf[1]);
    glBufferData(GL_ELEMENT_ARRAY_BUFFER, sizeof idx, idx, GL_STATIC_DRAW);
    glColorPointer(4, GL_UNSIGNED_BYTE, sizeof(struct vertex), (const void *)0);
    glVertexPointer(2, GL_FLOAT, sizeof(struct vertex), (const void *)4);
    /* The pointers keep the buffer: unbinding GL_ARRAY_BUFFER changes nothing. */
    glBindBuffer(GL_ARRAY_BUFFER, 0);
    glEnableClientState(GL_COLOR_ARRAY);
    glEnableClientState(GL_VERTEX_ARRAY);

    cell(32.0f, 32.0f);
    glDrawArrays(GL_TRIANGLES, 0, 24);
    cell(96.0f, 32.0f);
    glDrawElements(GL_TRIANGLES, 21, GL_UNSIGNED_SHORT, (const void *)(3 * sizeof(GLushort)));
    cell(32.0f, 96.0f);
    glMultiDrawArrays(GL_TRIANGLES, first, count, 2);
    glTranslatef(0.1f, 0.1f, 0.0f);
    glScalef(0.5f, 0.5f, 1.0f);
    glMultiDrawElementsEXT(GL_LINE_LOOP, count, GL_UNSIGNED_SHORT, offsets, 2);

    list = glGenLists(1);
    glNewList(list, GL_COMPILE);
    glDrawArrays(GL_TRIANGLES, 0, 24);
    glEndList();
    glBindBuffer(GL_ARRAY_BUFFER, buf[0]);
    map = glMapBuffer(GL_ARRAY_BUFFER, GL_WRITE_ONLY);
    for (i = 0; i < 24; i++) {
        map[i].pos[0] *= 0.6f;
        map[i].color[3] = (GLubyte)(10 * i);
    }
    glUnmapBuffer(GL_ARRAY_BUFFER);
    cell(96.0f, 96.0f);
    glCallList(list);
    glEnable(GL_BLEND);
    glBlendFuncSeparate(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA, GL_ONE, GL_ONE_MINUS_SRC_ALPHA);
    glBlendEquation(GL_FUNC_ADD);
    glRotatef(22.5f, 0.0f, 0.0f, 1.0f);
    glDrawArrays(GL_TRIANGLES, 0, 24);
    glDisable(GL_BLEND);
    glDeleteBuffers(2, buf);
    glDeleteLists(list, 1);
    return end_test();
}
