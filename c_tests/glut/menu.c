/* Menus: a main menu with a submenu on the right button. */
#include <GL/glut.h>
#include <stdio.h>

static int main_menu, colour_menu;

static void display(void) { glClear(GL_COLOR_BUFFER_BIT); glFlush(); }
static void mouse(int b, int s, int x, int y) { printf("mouse %d %d %d %d\n", b, s, x, y); }
static void status(int s, int x, int y) { printf("status %d %d %d\n", s, x, y); }

static void choose(int value)
{
    printf("menu %d value %d current %d window %d\n", glutGetMenu() == main_menu ? 1 : 2, value,
           glutGetMenu(), glutGetWindow());
    if (value == 3) {
        /* Change the menu from inside its callback. */
        glutSetMenu(main_menu);
        glutChangeToMenuEntry(2, "Renamed", 30);
        glutRemoveMenuItem(1);
        printf("items %d\n", glutGet(GLUT_MENU_NUM_ITEMS));
    }
}

int main(int argc, char **argv)
{
    glutInit(&argc, argv);
    glutInitWindowSize(20, 20);
    glutCreateWindow("menu");
    glutDisplayFunc(display);
    glutMouseFunc(mouse);
    glutMenuStatusFunc(status);
    colour_menu = glutCreateMenu(choose);
    glutAddMenuEntry("Red", 10);
    glutAddMenuEntry("Blue", 11);
    main_menu = glutCreateMenu(choose);
    glutAddSubMenu("Colours", colour_menu);
    glutAddMenuEntry("Change me", 3);
    glutAddMenuEntry("Quit program", 4);
    glutAttachMenu(GLUT_RIGHT_BUTTON);
    printf("menus %d %d items %d\n", colour_menu, main_menu, glutGet(GLUT_MENU_NUM_ITEMS));
    glutMainLoop();
    return 3;
}
