/* Forks without end: every process keeps forking. */
#include <unistd.h>
int main(void) {
    for (;;)
        fork();
}
