/* Makes the compiler read without end: only the build's memory limit
 * stops it. */
#include "/dev/zero"
int main(void) { return 0; }
