/* directional.c -- a distant (directional) light next to a point light.
 *
 * Lecture 19, "Distance and Direction": a light position is given in
 * homogeneous coordinates. With w = 1 it is a point at a finite location;
 * with w = 0 the same x, y, z is a direction, the light of a source
 * infinitely far away whose rays are all parallel.
 *   left:  GL_POSITION (-2, 2, 1, 0): every ball is lit from the same side,
 *          the flat floor gets one shade everywhere
 *   right: GL_POSITION (-2, 2, 1, 1): the light is a point just above the
 *          scene, each ball is lit from a different side and the floor is
 *          brightest under the light
 *
 *   w   toggle w of the right-hand light between 1 and 0
 *
 * softgl-demo: --size 800x400
 * softgl-demo both-w0: --size 800x400 --events "key:w"
 */

#include <math.h>
#include <GL/glut.h>

#define PI 3.14159265358979

GLfloat right_w = 1.0;
int win_w = 800, win_h = 400;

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

void scene(GLfloat w)
{
    GLfloat pos[4];
    GLfloat floor_color[] = {0.6, 0.65, 0.6, 1.0};
    GLfloat ball_color[] = {0.9, 0.8, 0.3, 1.0};
    GLfloat white[] = {1.0, 1.0, 1.0, 1.0};
    GLfloat none[] = {0.0, 0.0, 0.0, 1.0};
    int i, j;

    pos[0] = -2.0;
    pos[1] = 2.0;
    pos[2] = 1.0;
    pos[3] = w;

    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    gluLookAt(0.0, 6.0, 8.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0);
    glLightfv(GL_LIGHT0, GL_POSITION, pos);

    glMaterialfv(GL_FRONT, GL_AMBIENT_AND_DIFFUSE, floor_color);
    glMaterialfv(GL_FRONT, GL_SPECULAR, none);
    floor_grid(48);

    glMaterialfv(GL_FRONT, GL_AMBIENT_AND_DIFFUSE, ball_color);
    glMaterialfv(GL_FRONT, GL_SPECULAR, white);
    glMaterialf(GL_FRONT, GL_SHININESS, 60.0);
    for (i = -1; i <= 1; i++)
        for (j = -1; j <= 1; j++) {
            glPushMatrix();
            glTranslatef(2.5 * i, 0.5, 2.5 * j);
            ball(0.5, 32, 16);
            glPopMatrix();
        }
}

void display(void)
{
    int w = win_w / 2;

    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);

    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    gluPerspective(45.0, (GLfloat) w / (GLfloat) win_h, 1.0, 30.0);

    glViewport(0, 0, w, win_h);
    scene(0.0);
    glViewport(w, 0, w, win_h);
    scene(right_w);

    glutSwapBuffers();
}

void keys(unsigned char key, int x, int y)
{
    if (key == 'w')
        right_w = 1.0 - right_w;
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
    GLfloat dim[] = {0.05, 0.05, 0.05, 1.0};

    glutInit(&argc, argv);
    glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGB | GLUT_DEPTH);
    glutInitWindowSize(800, 400);
    glutCreateWindow("directional and point light");
    glutDisplayFunc(display);
    glutReshapeFunc(reshape);
    glutKeyboardFunc(keys);

    glLightfv(GL_LIGHT0, GL_DIFFUSE, white);
    glLightfv(GL_LIGHT0, GL_SPECULAR, white);
    glLightfv(GL_LIGHT0, GL_AMBIENT, dim);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glEnable(GL_DEPTH_TEST);
    glClearColor(0.2, 0.25, 0.35, 1.0);
    glutMainLoop();
    return 0;
}
