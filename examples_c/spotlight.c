/* spotlight.c -- a spotlight: cutoff angle and exponent.
 *
 * Lecture 19, "Simple Light Sources": a spotlight restricts the light of a
 * point source to a cone. GL_SPOT_CUTOFF is the half-angle of the cone,
 * GL_SPOT_EXPONENT concentrates the light towards its axis: inside the cone
 * the light is multiplied by cos(angle to the axis) ^ exponent.
 * The same spot, 4 units above a floor and a ball, three times:
 *   left:   cutoff 20, exponent 0    (a hard-edged disc)
 *   middle: cutoff 20, exponent 40   (the same cone, dimming towards its edge)
 *   right:  cutoff 45, exponent 4    (a wide, soft cone)
 * The floor is a 96 x 96 grid: lighting is computed at the vertices, so the
 * edge of the cone is only as sharp as the grid.
 *
 *   arrow keys   tilt the spot
 *
 * softgl-demo: --size 900x300
 * softgl-demo tilted: --size 900x300 --events "special:LEFT special:LEFT special:UP"
 */

#include <math.h>
#include <GL/glut.h>

#define PI 3.14159265358979

GLfloat spot_dir[] = {0.0, -1.0, 0.0};
GLfloat cutoff[3] = {20.0, 20.0, 45.0};
GLfloat exponent[3] = {0.0, 40.0, 4.0};
int win_w = 900, win_h = 300;

void ball(GLfloat r, int slices, int stacks)
{
    int i, j;
    double t0, t1, p;

    for (i = 0; i < stacks; i++) {
        t0 = PI * (-0.5 + (double) i / stacks);
        t1 = PI * (-0.5 + (double) (i + 1) / stacks);
        glBegin(GL_QUAD_STRIP);
        for (j = 0; j <= slices; j++) {
            p = 2.0 * PI * j / slices;
            glNormal3f(cos(t0) * cos(p), sin(t0), cos(t0) * sin(p));
            glVertex3f(r * cos(t0) * cos(p), r * sin(t0), r * cos(t0) * sin(p));
            glNormal3f(cos(t1) * cos(p), sin(t1), cos(t1) * sin(p));
            glVertex3f(r * cos(t1) * cos(p), r * sin(t1), r * cos(t1) * sin(p));
        }
        glEnd();
    }
}

void floor_grid(int n)
{
    int i, j;
    GLfloat x, z0, z1, step = 8.0 / n;

    glNormal3f(0.0, 1.0, 0.0);
    for (i = 0; i < n; i++) {
        z0 = -4.0 + i * step;
        z1 = z0 + step;
        glBegin(GL_QUAD_STRIP);
        for (j = 0; j <= n; j++) {
            x = -4.0 + j * step;
            glVertex3f(x, 0.0, z1);
            glVertex3f(x, 0.0, z0);
        }
        glEnd();
    }
}

void scene(int k)
{
    GLfloat pos[] = {0.0, 4.0, 0.0, 1.0};
    GLfloat floor_color[] = {0.7, 0.7, 0.7, 1.0};
    GLfloat ball_color[] = {0.2, 0.5, 0.9, 1.0};
    GLfloat white[] = {1.0, 1.0, 1.0, 1.0};
    GLfloat none[] = {0.0, 0.0, 0.0, 1.0};

    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    gluLookAt(0.0, 6.0, 7.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0);

    /* position and direction are both taken through the modelview now */
    glLightfv(GL_LIGHT0, GL_POSITION, pos);
    glLightfv(GL_LIGHT0, GL_SPOT_DIRECTION, spot_dir);
    glLightf(GL_LIGHT0, GL_SPOT_CUTOFF, cutoff[k]);
    glLightf(GL_LIGHT0, GL_SPOT_EXPONENT, exponent[k]);

    glMaterialfv(GL_FRONT, GL_AMBIENT_AND_DIFFUSE, floor_color);
    glMaterialfv(GL_FRONT, GL_SPECULAR, none);
    floor_grid(96);

    glMaterialfv(GL_FRONT, GL_AMBIENT_AND_DIFFUSE, ball_color);
    glMaterialfv(GL_FRONT, GL_SPECULAR, white);
    glMaterialf(GL_FRONT, GL_SHININESS, 30.0);
    glPushMatrix();
    glTranslatef(0.6, 0.5, 0.6);
    ball(0.5, 32, 16);
    glPopMatrix();
}

void display(void)
{
    int k, w = win_w / 3;

    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    for (k = 0; k < 3; k++) {
        glViewport(k * w, 0, w, win_h);
        glMatrixMode(GL_PROJECTION);
        glLoadIdentity();
        gluPerspective(40.0, (GLfloat) w / (GLfloat) win_h, 1.0, 30.0);
        scene(k);
    }
    glutSwapBuffers();
}

void special(int key, int x, int y)
{
    if (key == GLUT_KEY_LEFT) spot_dir[0] -= 0.1;
    if (key == GLUT_KEY_RIGHT) spot_dir[0] += 0.1;
    if (key == GLUT_KEY_UP) spot_dir[2] -= 0.1;
    if (key == GLUT_KEY_DOWN) spot_dir[2] += 0.1;
    glutPostRedisplay();
}

void reshape(int w, int h)
{
    win_w = w;
    win_h = h;
}

int main(int argc, char **argv)
{
    GLfloat white[] = {1.0, 1.0, 1.0, 1.0};
    GLfloat none[] = {0.0, 0.0, 0.0, 1.0};
    GLfloat dark[] = {0.1, 0.1, 0.1, 1.0};

    glutInit(&argc, argv);
    glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGB | GLUT_DEPTH);
    glutInitWindowSize(900, 300);
    glutCreateWindow("spotlight");
    glutDisplayFunc(display);
    glutReshapeFunc(reshape);
    glutSpecialFunc(special);

    glLightfv(GL_LIGHT0, GL_DIFFUSE, white);
    glLightfv(GL_LIGHT0, GL_SPECULAR, white);
    glLightfv(GL_LIGHT0, GL_AMBIENT, none);
    glLightModelfv(GL_LIGHT_MODEL_AMBIENT, dark);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glEnable(GL_DEPTH_TEST);
    glClearColor(0.0, 0.0, 0.0, 1.0);
    glutMainLoop();
    return 0;
}
