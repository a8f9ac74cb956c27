/* Vertex-array state and errors. */
#include "../common.h"

int main(void)
{
    GLfloat v[12] = {0};
    GLvoid *p;
    begin_state_test();
    SHOW_GET(GL_VERTEX_ARRAY_SIZE, 1);
    SHOW_GET(GL_VERTEX_ARRAY_TYPE, 1);
    SHOW_GET(GL_COLOR_ARRAY_SIZE, 1);
    SHOW_GET(GL_TEXTURE_COORD_ARRAY_SIZE, 1);
    SHOW_GET(GL_NORMAL_ARRAY_TYPE, 1);
    show_enabled("GL_VERTEX_ARRAY", GL_VERTEX_ARRAY);
    glVertexPointer(3, GL_FLOAT, 16, v);
    show_error("glVertexPointer");
    SHOW_GET(GL_VERTEX_ARRAY_SIZE, 1);
    SHOW_GET(GL_VERTEX_ARRAY_STRIDE, 1);
    glGetPointerv(GL_VERTEX_ARRAY_POINTER, &p);
    printf("GL_VERTEX_ARRAY_POINTER.same %d\n", p == (GLvoid *)v);
    glVertexPointer(1, GL_FLOAT, 0, v);
    show_error("glVertexPointer(size 1)");
    glVertexPointer(3, GL_UNSIGNED_BYTE, 0, v);
    show_error("glVertexPointer(ubyte)");
    glVertexPointer(3, GL_FLOAT, -1, v);
    show_error("glVertexPointer(stride -1)");
    glColorPointer(2, GL_FLOAT, 0, v);
    show_error("glColorPointer(size 2)");
    glNormalPointer(GL_UNSIGNED_BYTE, 0, v);
    show_error("glNormalPointer(ubyte)");
    glTexCoordPointer(5, GL_FLOAT, 0, v);
    show_error("glTexCoordPointer(size 5)");
    glEnableClientState(0x1234);
    show_error("glEnableClientState(bad)");
    glEnableClientState(GL_VERTEX_ARRAY);
    show_enabled("GL_VERTEX_ARRAY", GL_VERTEX_ARRAY);
    glDrawArrays(0x1234, 0, 3);
    show_error("glDrawArrays(bad mode)");
    glDrawArrays(GL_TRIANGLES, 0, -1);
    show_error("glDrawArrays(count -1)");
    glDrawElements(GL_TRIANGLES, 3, GL_FLOAT, v);
    show_error("glDrawElements(float indices)");
    glDrawElements(GL_TRIANGLES, -1, GL_UNSIGNED_BYTE, v);
    show_error("glDrawElements(count -1)");
    glDrawRangeElements(GL_TRIANGLES, 2, 1, 3, GL_UNSIGNED_BYTE, v);
    show_error("glDrawRangeElements(end < start)");
    glBegin(GL_TRIANGLES);
    glDrawArrays(GL_TRIANGLES, 0, 3);
    glEnd();
    show_error("glDrawArrays(inside begin)");
    glInterleavedArrays(0x1234, 0, v);
    show_error("glInterleavedArrays(bad)");
    glInterleavedArrays(GL_N3F_V3F, 0, v);
    show_enabled("GL_NORMAL_ARRAY", GL_NORMAL_ARRAY);
    show_enabled("GL_COLOR_ARRAY", GL_COLOR_ARRAY);
    SHOW_GET(GL_NORMAL_ARRAY_STRIDE, 1);
    SHOW_GET(GL_VERTEX_ARRAY_STRIDE, 1);
    glDisableClientState(GL_VERTEX_ARRAY);
    glDisableClientState(GL_NORMAL_ARRAY);
    return end_state_test();
}
