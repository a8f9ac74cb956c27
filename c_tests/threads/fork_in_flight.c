/* softgl only (not compared with Mesa): a process that forks, or destroys
 * its context, while triangles are being shaded on softgl's worker thread.
 *
 * Clears (on softgl's helper threads), then draws a grid of 32,768
 * triangles (c_tests/grid.h) and forks at once: the child, which has none
 * of the parent's threads (worker, helpers), reads the buffer, draws
 * another grid and reads again; it must see every triangle both times and
 * exit within its alarm (a child waiting for a thread it does not have is
 * killed by SIGALRM, and the parent says so). The parent reads too. Then a
 * context destroyed with a grid unshaded leaves no thread behind (counted
 * in /proc/self/task: the helpers are joined with the last context).
 * Prints one line per check; exits 1 when one fails. */
#include <dirent.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>
#include "../common.h"
#include "../grid.h"

static int failures;

static void check(const char *what, int ok)
{
    printf("%s %s\n", what, ok ? "ok" : "FAILED");
    failures += !ok;
}

static int all_drawn(void)
{
    grid_read();
    return grid_drawn(grid_pixels, GRID_W, GRID_H) == GRID_W * GRID_H;
}

/* The threads of this process. */
static int threads(void)
{
    DIR *d = opendir("/proc/self/task");
    struct dirent *e;
    int n = 0;
    if (!d)
        return -1;
    while ((e = readdir(d)))
        n += e->d_name[0] != '.';
    closedir(d);
    return n;
}

int main(void)
{
    pid_t child;
    int status = 0;

    make_test_context(GRID_W, GRID_H, 0);
    grid_projection();
    glClearColor(0, 0, 0, 0);
    /* A clear alone, done by the bands on the threads: the pool's helpers
     * are started, and alive when the process forks. */
    glClear(GL_COLOR_BUFFER_BIT);
    glFinish();
    glClear(GL_COLOR_BUFFER_BIT);
    draw_grid(0);
    fflush(stdout);
    child = fork();
    if (child < 0) {
        perror("fork");
        return 1;
    }
    if (child == 0) {
        int first, second;
        alarm(20);
        first = all_drawn();
        glClear(GL_COLOR_BUFFER_BIT);
        draw_grid(1);
        second = all_drawn();
        _exit(first && second ? 0 : 1);
    }
    check("parent.read", all_drawn());
    if (waitpid(child, &status, 0) != child)
        status = -1;
    if (WIFSIGNALED(status))
        printf("child killed by signal %d\n", WTERMSIG(status));
    check("child.read", WIFEXITED(status) && WEXITSTATUS(status) == 0);

    glClear(GL_COLOR_BUFFER_BIT);
    draw_grid(2);
    OSMesaDestroyContext(test_ctx);
    free(test_buffer);
    check("destroyed.threads", threads() == 1);
    return failures ? 1 : 0;
}
