/* GL_POINT_SMOOTH state: the capability (default, enabled, saved by
 * GL_POINT_BIT and GL_ENABLE_BIT), the smooth point size range and
 * granularity, and the point-smooth hint. */
#include "../common.h"

#ifndef GL_SMOOTH_POINT_SIZE_RANGE
#define GL_SMOOTH_POINT_SIZE_RANGE 0x0B12
#define GL_SMOOTH_POINT_SIZE_GRANULARITY 0x0B13
#endif

int main(void)
{
    begin_state_test();
    SHOW_ENABLED(GL_POINT_SMOOTH);
    SHOW_GET(GL_POINT_SMOOTH, 1);
    SHOW_GET(GL_SMOOTH_POINT_SIZE_RANGE, 2);
    SHOW_GET(GL_SMOOTH_POINT_SIZE_GRANULARITY, 1);
    SHOW_GET(GL_POINT_SMOOTH_HINT, 1);
    glEnable(GL_POINT_SMOOTH);
    show_error("enable");
    SHOW_ENABLED(GL_POINT_SMOOTH);
    glPushAttrib(GL_POINT_BIT);
    glDisable(GL_POINT_SMOOTH);
    SHOW_ENABLED(GL_POINT_SMOOTH);
    glPopAttrib();
    printf("after GL_POINT_BIT pop\n");
    SHOW_ENABLED(GL_POINT_SMOOTH);
    glPushAttrib(GL_ENABLE_BIT);
    glDisable(GL_POINT_SMOOTH);
    glPopAttrib();
    printf("after GL_ENABLE_BIT pop\n");
    SHOW_ENABLED(GL_POINT_SMOOTH);
    glHint(GL_POINT_SMOOTH_HINT, GL_NICEST);
    SHOW_GET(GL_POINT_SMOOTH_HINT, 1);
    glPointSize(0.5f);
    glBegin(GL_POINTS);
    glVertex2f(0.0f, 0.0f);
    glEnd();
    show_error("draw");
    return 0;
}
