#pragma once
// How the OpenMP threads of the DEM core wait for each other (docs/performance.md, "Threads
// waiting at barriers"). A DEM step has a few barriers; at a few thousand particles a step
// takes 100-500 us, so how a thread waits at a barrier decides the two-thread speed-up:
//   - GNU OpenMP's default (spin about 300000 times, then sleep) collapses by 10-100x when
//     other processes compete for the cores;
//   - OMP_WAIT_POLICY=passive (sleep at once) costs a futex sleep and wake per barrier: two
//     threads were slower than one at 5000 particles;
//   - a spin of 10000 then sleep is the fastest on a quiet machine (bench, 14 000 particles,
//     2 threads: 2.1e7 particle-steps/s against 1.5e7 with a spin of 1000), but collapses
//     (3e6 against 1e7) when another multi-threaded process competes for the cores;
//   - a spin of 1000 then sleep holds up under competition.
// So the program looks at the machine when it starts: with every processor idle (measured
// over 100 ms from /proc/stat) it spins 10000 times, otherwise 1000.
// libgomp reads these variables when it is loaded, before main(), so the front ends call
// useShortSpinWait() first thing: when the user has set neither OMP_WAIT_POLICY nor
// GOMP_SPINCOUNT it sets GOMP_SPINCOUNT and re-executes the program once (same arguments,
// same process id). Results do not depend on it: only the waiting changes.
namespace bulkshift::assess {

/// The spin count for a machine with `cpus` processors of which `idleCpus` were idle: 10000
/// when all were (within half a processor) and there are at least two, else 1000.
int spinCountFor(double idleCpus, int cpus);

/// Sets GOMP_SPINCOUNT (spinCountFor the machine now) and re-executes argv (the file
/// /proc/self/exe names) when neither OMP_WAIT_POLICY nor GOMP_SPINCOUNT is set and the build
/// uses OpenMP; returns (doing nothing) otherwise or if the re-execution fails. Call it before
/// any thread exists.
void useShortSpinWait(int argc, char** argv);

}  // namespace bulkshift::assess
