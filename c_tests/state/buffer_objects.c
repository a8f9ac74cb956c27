/* GL 1.5 buffer objects, GL 1.4 blend and multi-draw state, and the client
 * arrays glEnable accepts as glEnableClientState. */
#define GL_GLEXT_PROTOTYPES 1
#include "../common.h"

static void show_buffer(const char *what, GLenum target)
{
    GLint v;
    printf("%s", what);
    glGetBufferParameteriv(target, GL_BUFFER_SIZE, &v);
    printf(" size %d", v);
    glGetBufferParameteriv(target, GL_BUFFER_USAGE, &v);
    printf(" usage 0x%04x", v);
    glGetBufferParameteriv(target, GL_BUFFER_ACCESS, &v);
    printf(" access 0x%04x", v);
    glGetBufferParameteriv(target, GL_BUFFER_MAPPED, &v);
    printf(" mapped %d\n", v);
}

int main(void)
{
    GLuint names[3], deleted = 0;
    GLubyte bytes[8] = {1, 2, 3, 4, 5, 6, 7, 8}, back[8] = {0};
    GLubyte *map;
    void *p = &p;
    begin_state_test();

    /* Names and bindings. */
    SHOW_GET(GL_ARRAY_BUFFER_BINDING, 1);
    glGenBuffers(3, names);
    show_error("glGenBuffers");
    printf("names %u %u %u\n", names[0], names[1], names[2]);
    printf("glIsBuffer(unbound) %d\n", glIsBuffer(names[0]));
    glGenBuffers(-1, names);
    show_error("glGenBuffers(-1)");
    glBindBuffer(GL_ARRAY_BUFFER, names[0]);
    show_error("glBindBuffer");
    printf("glIsBuffer(bound) %d\n", glIsBuffer(names[0]));
    glBindBuffer(0x1234, names[0]);
    show_error("glBindBuffer(bad target)");
    glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, names[1]);
    SHOW_GET(GL_ARRAY_BUFFER_BINDING, 1);
    SHOW_GET(GL_ELEMENT_ARRAY_BUFFER_BINDING, 1);
    show_buffer("fresh", GL_ARRAY_BUFFER);

    /* Data. */
    glBufferData(GL_ARRAY_BUFFER, 8, bytes, GL_DYNAMIC_DRAW);
    show_error("glBufferData");
    show_buffer("with data", GL_ARRAY_BUFFER);
    glBufferData(GL_ARRAY_BUFFER, -1, bytes, GL_STATIC_DRAW);
    show_error("glBufferData(size -1)");
    glBufferData(GL_ARRAY_BUFFER, 8, bytes, 0x1234);
    show_error("glBufferData(bad usage)");
    glBufferSubData(GL_ARRAY_BUFFER, 2, 2, bytes + 6);
    show_error("glBufferSubData");
    glBufferSubData(GL_ARRAY_BUFFER, 7, 2, bytes);
    show_error("glBufferSubData(past the end)");
    glGetBufferSubData(GL_ARRAY_BUFFER, 0, 8, back);
    show_error("glGetBufferSubData");
    printf("contents %d %d %d %d %d %d %d %d\n", back[0], back[1], back[2], back[3], back[4], back[5], back[6],
           back[7]);

    /* Mapping. */
    map = glMapBuffer(GL_ARRAY_BUFFER, GL_READ_WRITE);
    show_error("glMapBuffer");
    printf("mapped pointer %d\n", map != NULL);
    glGetBufferPointerv(GL_ARRAY_BUFFER, GL_BUFFER_MAP_POINTER, &p);
    printf("GL_BUFFER_MAP_POINTER.same %d\n", p == (void *)map);
    show_buffer("mapped", GL_ARRAY_BUFFER);
    map[0] = 42;
    glMapBuffer(GL_ARRAY_BUFFER, GL_READ_ONLY);
    show_error("glMapBuffer(twice)");
    glBufferSubData(GL_ARRAY_BUFFER, 0, 1, bytes);
    show_error("glBufferSubData(mapped)");
    printf("glUnmapBuffer %d\n", glUnmapBuffer(GL_ARRAY_BUFFER));
    show_error("glUnmapBuffer");
    printf("glUnmapBuffer(again) %d\n", glUnmapBuffer(GL_ARRAY_BUFFER));
    show_error("glUnmapBuffer(again)");
    glGetBufferPointerv(GL_ARRAY_BUFFER, GL_BUFFER_MAP_POINTER, &p);
    printf("GL_BUFFER_MAP_POINTER.null %d\n", p == NULL);
    glGetBufferSubData(GL_ARRAY_BUFFER, 0, 1, back);
    printf("written through the map %d\n", back[0]);
    glMapBuffer(GL_ARRAY_BUFFER, 0x1234);
    show_error("glMapBuffer(bad access)");

    /* Array pointers take the binding; the client attribute stack keeps it. */
    glVertexPointer(3, GL_FLOAT, 0, (void *)16);
    SHOW_GET(GL_VERTEX_ARRAY_BUFFER_BINDING, 1);
    glGetPointerv(GL_VERTEX_ARRAY_POINTER, &p);
    printf("GL_VERTEX_ARRAY_POINTER offset %ld\n", (long)(size_t)p);
    glPushClientAttrib(GL_CLIENT_VERTEX_ARRAY_BIT);
    glBindBuffer(GL_ARRAY_BUFFER, 0);
    glVertexPointer(2, GL_FLOAT, 0, bytes);
    SHOW_GET(GL_VERTEX_ARRAY_BUFFER_BINDING, 1);
    glPopClientAttrib();
    SHOW_GET(GL_ARRAY_BUFFER_BINDING, 1);
    SHOW_GET(GL_VERTEX_ARRAY_BUFFER_BINDING, 1);
    SHOW_GET(GL_VERTEX_ARRAY_SIZE, 1);

    /* Deleting unbinds. */
    glDeleteBuffers(1, &names[0]);
    show_error("glDeleteBuffers");
    printf("glIsBuffer(deleted) %d\n", glIsBuffer(names[0]));
    SHOW_GET(GL_ARRAY_BUFFER_BINDING, 1);
    SHOW_GET(GL_VERTEX_ARRAY_BUFFER_BINDING, 1);
    glDeleteBuffers(1, &deleted);
    show_error("glDeleteBuffers(0)");
    glDeleteBuffers(-1, names);
    show_error("glDeleteBuffers(-1)");
    glBufferData(GL_ARRAY_BUFFER, 4, NULL, GL_STATIC_DRAW);
    show_error("glBufferData(no buffer bound)");
    glBegin(GL_POINTS);
    glBindBuffer(GL_ARRAY_BUFFER, names[2]);
    glEnd();
    show_error("glBindBuffer(inside begin)");

    /* GL 1.4 blending. */
    glBlendFuncSeparate(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA, GL_ONE, GL_ZERO);
    show_error("glBlendFuncSeparate");
    SHOW_GET(GL_BLEND_SRC_RGB, 1);
    SHOW_GET(GL_BLEND_DST_RGB, 1);
    SHOW_GET(GL_BLEND_SRC_ALPHA, 1);
    SHOW_GET(GL_BLEND_DST_ALPHA, 1);
    glBlendFuncSeparate(GL_ONE, GL_ONE, 0x1234, GL_ONE);
    show_error("glBlendFuncSeparate(bad)");
    glBlendEquationEXT(GL_MAX);
    SHOW_GET(GL_BLEND_EQUATION, 1);
    glBlendColorEXT(0.25f, 0.5f, 0.75f, 1.0f);
    SHOW_GET(GL_BLEND_COLOR, 4);

    /* Multi-draw errors. */
    {
        GLint first[2] = {0, 0};
        GLsizei count[2] = {3, -1};
        glMultiDrawArrays(GL_TRIANGLES, first, count, -1);
        show_error("glMultiDrawArrays(primcount -1)");
        glMultiDrawArrays(0x1234, first, count, 1);
        show_error("glMultiDrawArrays(bad mode)");
        glMultiDrawArrays(GL_TRIANGLES, first, count, 2);
        show_error("glMultiDrawArrays(count -1)");
    }

    /* Client arrays through glEnable, and multisampling. */
    glEnable(GL_COLOR_ARRAY);
    show_error("glEnable(GL_COLOR_ARRAY)");
    show_enabled("GL_COLOR_ARRAY", GL_COLOR_ARRAY);
    glDisable(GL_COLOR_ARRAY);
    show_error("glDisable(GL_COLOR_ARRAY)");
    show_enabled("GL_COLOR_ARRAY", GL_COLOR_ARRAY);
    SHOW_GET(GL_SAMPLES, 1);
    SHOW_GET(GL_SAMPLE_BUFFERS, 1);
    return end_state_test();
}
