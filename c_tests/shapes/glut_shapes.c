/* Every GLUT shape, solid (lit) and wire, on a 6 x 4 grid: rendered by
 * softgl's GLUT and by freeglut (tests/shapes.rs compares the pictures).
 * Double buffered; the first frame is the picture.
 */
#include <GL/glut.h>
#include <GL/freeglut.h>

#define COLS 6
#define ROWS 4

static int width = 480, height = 320;

static void cell(int i)
{
    int col = i % COLS, row = ROWS - 1 - i / COLS;
    int w = width / COLS, h = height / ROWS;
    glViewport(col * w, row * h, w, h);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    gluPerspective(35.0, (double)w / h, 1.0, 20.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    gluLookAt(2.5, 3.0, 4.5, 0, 0, 0, 0, 1, 0);
}

static void lit(int on)
{
    if (on)
        glEnable(GL_LIGHTING);
    else
        glDisable(GL_LIGHTING);
}

static void display(void)
{
    static double origin[3] = {0, 0, 0};
    int i = 0;

    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);

    /* Solids: */
    lit(1);
    cell(i++), glutSolidSphere(1.2, 20, 14);
    cell(i++), glutSolidCube(1.6);
    cell(i++), glRotatef(-90, 1, 0, 0), glTranslatef(0, 0, -1), glutSolidCone(1.0, 2.0, 18, 6);
    cell(i++), glutSolidTorus(0.35, 0.9, 14, 24);
    cell(i++), glScalef(1.3, 1.3, 1.3), glutSolidTetrahedron();
    cell(i++), glScalef(1.3, 1.3, 1.3), glutSolidOctahedron();
    cell(i++), glScalef(0.7, 0.7, 0.7), glutSolidDodecahedron();
    cell(i++), glScalef(1.3, 1.3, 1.3), glutSolidIcosahedron();
    cell(i++), glScalef(1.3, 1.3, 1.3), glutSolidRhombicDodecahedron();
    cell(i++), glRotatef(-90, 1, 0, 0), glTranslatef(0, 0, -1), glutSolidCylinder(0.8, 2.0, 16, 4);
    cell(i++), glScalef(1.4, 1.4, 1.4), glutSolidSierpinskiSponge(3, origin, 1.0);
    cell(i++), glutSolidTeapot(1.0);

    /* Wire: */
    lit(0);
    glColor3f(0.9f, 0.9f, 0.6f);
    cell(i++), glutWireSphere(1.2, 16, 10);
    cell(i++), glutWireCube(1.6);
    cell(i++), glRotatef(-90, 1, 0, 0), glTranslatef(0, 0, -1), glutWireCone(1.0, 2.0, 12, 4);
    cell(i++), glutWireTorus(0.35, 0.9, 10, 18);
    cell(i++), glScalef(1.3, 1.3, 1.3), glutWireTetrahedron();
    cell(i++), glScalef(1.3, 1.3, 1.3), glutWireOctahedron();
    cell(i++), glScalef(0.7, 0.7, 0.7), glutWireDodecahedron();
    cell(i++), glScalef(1.3, 1.3, 1.3), glutWireIcosahedron();
    cell(i++), glutWireTeapot(1.0);
    /* A lit wire teacup and the solid teaspoon. */
    lit(1);
    cell(i++), glutWireTeacup(1.5);
    cell(i++), glutSolidTeaspoon(1.5);
    cell(i++), glRotatef(-90, 1, 0, 0), glTranslatef(0, 0, -1), glutWireCylinder(0.8, 2.0, 12, 3);

    glutSwapBuffers();
}

static void reshape(int w, int h)
{
    width = w;
    height = h;
}

int main(int argc, char **argv)
{
    static const GLfloat light_pos[4] = {2.0f, 4.0f, 3.0f, 0.0f};
    static const GLfloat copper[4] = {0.8f, 0.45f, 0.25f, 1.0f};
    static const GLfloat white[4] = {1, 1, 1, 1};

    glutInit(&argc, argv);
    glutInitDisplayMode(GLUT_RGB | GLUT_DOUBLE | GLUT_DEPTH);
    glutInitWindowSize(width, height);
    glutCreateWindow("GLUT shapes");
    glutDisplayFunc(display);
    glutReshapeFunc(reshape);

    glClearColor(0.1f, 0.1f, 0.15f, 1.0f);
    glEnable(GL_DEPTH_TEST);
    glEnable(GL_LIGHT0);
    glLightfv(GL_LIGHT0, GL_POSITION, light_pos);
    glMaterialfv(GL_FRONT, GL_AMBIENT_AND_DIFFUSE, copper);
    glMaterialfv(GL_FRONT, GL_SPECULAR, white);
    glMaterialf(GL_FRONT, GL_SHININESS, 30.0f);
    glEnable(GL_NORMALIZE);

    glutMainLoop();
    return 0;
}
