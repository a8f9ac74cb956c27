/* GL_CURRENT_RASTER_DISTANCE, the fog coordinate of pixel rectangles and
 * bitmaps (§2.13): the eye-space distance to the raster position, or,
 * while GL_FOG_COORDINATE_SOURCE is GL_FOG_COORDINATE, the current fog
 * coordinate as it is (negative included), fog enabled or not. */
#include "../common.h"
#include <GL/glext.h>

typedef void (*fog_coordf)(GLfloat);

static void show_distance(const char *name)
{
    GLfloat d = -99.0f;
    glGetFloatv(GL_CURRENT_RASTER_DISTANCE, &d);
    printf("%s", name);
    print_approx(d);
    printf("\n");
    show_error(name);
}

int main(void)
{
    fog_coordf fc = (fog_coordf)OSMesaGetProcAddress("glFogCoordfEXT");
    begin_state_test();
    show_distance("default");
    glMatrixMode(GL_PROJECTION);
    glOrtho(0, 16, 0, 16, -10, 10);
    glMatrixMode(GL_MODELVIEW);
    glRasterPos3f(3, 4, -2);
    show_distance("eye.fog_off");
    glTranslatef(1, 1, 0);
    glRasterPos3f(3, 4, -2);
    show_distance("eye.translated");
    glLoadIdentity();
    glEnable(GL_FOG);
    glRasterPos3f(3, 4, -2);
    show_distance("eye.fog_on");
    fc(7.5f);
    show_distance("fog_coord.before_raster_pos");
    glFogi(GL_FOG_COORDINATE_SOURCE, GL_FOG_COORDINATE);
    glRasterPos3f(3, 4, -2);
    show_distance("fog_coord");
    fc(-7.5f);
    glRasterPos3f(3, 4, -2);
    show_distance("fog_coord.negative");
    glDisable(GL_FOG);
    glRasterPos3f(3, 4, -2);
    show_distance("fog_coord.fog_off");
    glFogi(GL_FOG_COORDINATE_SOURCE, GL_FRAGMENT_DEPTH);
    glRasterPos3f(0, 0, -6);
    show_distance("eye.on_axis");
    return 0;
}
