/* GL calls from an atexit handler (course code frees and reads back there).
 * They used to abort the process: the C library runs thread-local
 * destructors before atexit handlers. Prints what the handler saw. */
#include "extremes.h"

static void at_end(void)
{
    const GLubyte *p;
    glClearColor(0, 1, 0, 1);
    glClear(GL_COLOR_BUFFER_BIT);
    p = ex_pixel(1, 1);
    printf("at_exit pixel %d %d %d error 0x%04x\n", p[0], p[1], p[2], glGetError());
    fflush(stdout);
    OSMesaDestroyContext(ex_ctx);
}

int main(void)
{
    ex_begin(4, 4);
    atexit(at_end);
    glEnable(0x1234);
    printf("main error 0x%04x\n", glGetError());
    exit(0);
}
