/* The gdb test program (tests/gdb.rs): 4 cores each compute into their row of a global array in
 * kernel(core); core 3 also stores its sum to `watched` (the watchpoint's target). Core 0 waits
 * for the others, then ends the run by writing 1 to `tohost` (pass: exit status 0). Built with
 * debug info; see README.md for the command. */
#define CORES 4
#define N 16

volatile int results[CORES][N];
volatile int watched;
volatile int done;
volatile unsigned tohost[2] __attribute__((section(".tohost")));

__attribute__((noinline)) int kernel(int core) {
    int sum = 0;
    for (int i = 0; i < N; i++) {
        int v = (core + 1) * i;
        results[core][i] = v;
        sum += v;
    }
    if (core == 3)
        watched = sum;
    return sum;
}

/* Called by the start-up (start.S) on every core with its id. */
void cstart(int core) {
    kernel(core);
    __atomic_fetch_add(&done, 1, __ATOMIC_SEQ_CST);
    if (core == 0) {
        while (done != CORES) {
        }
        tohost[0] = 1;
    }
    for (;;) {
    }
}
