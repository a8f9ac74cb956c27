/* Allocates and touches memory without end; writes through the null
 * pointer malloc returns once the address space is used up. */
#include <stdlib.h>
#include <string.h>
int main(void) {
    for (;;) {
        char *p = malloc(16 << 20);
        memset(p, 1, 16 << 20);
    }
}
