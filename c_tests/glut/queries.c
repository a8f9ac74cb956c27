/* glutInit's argv handling and the values of glutGet / glutDeviceGet. */
#include <GL/freeglut.h>
#include <stdio.h>
#include <string.h>

static void display(void) { glClear(GL_COLOR_BUFFER_BIT); glFlush(); }

int main(int argc, char **argv)
{
    int i, data = 5;
    printf("before init: state %d time %d\n", glutGet(GLUT_INIT_STATE), glutGet(GLUT_ELAPSED_TIME));
    glutInitDisplayMode(GLUT_RGBA | GLUT_DOUBLE | GLUT_DEPTH | GLUT_STENCIL);
    glutInit(&argc, argv);
    printf("argc %d:", argc);
    for (i = 0; i < argc; i++)
        printf(" [%s]", i == 0 ? "prog" : argv[i]);
    printf(" end %s\n", argv[argc] == NULL ? "NULL" : "set");
    printf("init %d %d %d %d mode %d\n", glutGet(GLUT_INIT_WINDOW_X), glutGet(GLUT_INIT_WINDOW_Y),
           glutGet(GLUT_INIT_WINDOW_WIDTH), glutGet(GLUT_INIT_WINDOW_HEIGHT), glutGet(GLUT_INIT_DISPLAY_MODE));
    glutCreateWindow("queries");
    glutDisplayFunc(display);
    printf("window %d,%d %dx%d\n", glutGet(GLUT_WINDOW_X), glutGet(GLUT_WINDOW_Y), glutGet(GLUT_WINDOW_WIDTH),
           glutGet(GLUT_WINDOW_HEIGHT));
    printf("buffer %d rgb %d %d %d alpha %d depth %d stencil %d accum %d double %d rgba %d\n",
           glutGet(GLUT_WINDOW_BUFFER_SIZE), glutGet(GLUT_WINDOW_RED_SIZE), glutGet(GLUT_WINDOW_GREEN_SIZE),
           glutGet(GLUT_WINDOW_BLUE_SIZE), glutGet(GLUT_WINDOW_ALPHA_SIZE), glutGet(GLUT_WINDOW_DEPTH_SIZE),
           glutGet(GLUT_WINDOW_STENCIL_SIZE), glutGet(GLUT_WINDOW_ACCUM_RED_SIZE), glutGet(GLUT_WINDOW_DOUBLEBUFFER),
           glutGet(GLUT_WINDOW_RGBA));
    printf("screen %dx%d possible %d version %d state %d action %d\n", glutGet(GLUT_SCREEN_WIDTH),
           glutGet(GLUT_SCREEN_HEIGHT), glutGet(GLUT_DISPLAY_MODE_POSSIBLE), glutGet(GLUT_VERSION),
           glutGet(GLUT_INIT_STATE), glutGet(GLUT_ACTION_ON_WINDOW_CLOSE));
    printf("devices keyboard %d mouse %d buttons %d tablet %d\n", glutDeviceGet(GLUT_HAS_KEYBOARD),
           glutDeviceGet(GLUT_HAS_MOUSE), glutDeviceGet(GLUT_NUM_MOUSE_BUTTONS), glutDeviceGet(GLUT_HAS_TABLET));
    glutIgnoreKeyRepeat(1);
    printf("ignore repeat %d\n", glutDeviceGet(GLUT_DEVICE_IGNORE_KEY_REPEAT));
    {
        const char *all = (const char *)glGetString(GL_EXTENSIONS);
        char first[128] = "";
        if (all)
            sscanf(all, "%127s", first);
        printf("first extension %d\n", first[0] ? glutExtensionSupported(first) : -1);
    }
    printf("extensions: bogus %d empty %d\n", glutExtensionSupported("GL_bogus_thing"), glutExtensionSupported(""));
    printf("proc glClear %d glutInit %d none %d\n", glutGetProcAddress("glClear") != NULL,
           glutGetProcAddress("glutInit") != NULL, glutGetProcAddress("glNoSuchFunction") != NULL);
    glutSetWindowData(&data);
    printf("data %d\n", *(int *)glutGetWindowData());
    printf("unknown %d\n", glutGet(0x7777));
    return 0;
}
