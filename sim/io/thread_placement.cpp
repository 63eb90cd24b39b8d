#include "thread_placement.hpp"

#if defined(__linux__)
#include <pthread.h>
#include <sched.h>
#endif

namespace magsim {

#if defined(__linux__)
int CurrentCpu() { return sched_getcpu(); }

void MoveOffCpu(int cpu) {
  cpu_set_t allowed;
  if (cpu < 0 || cpu >= CPU_SETSIZE || pthread_getaffinity_np(pthread_self(), sizeof allowed, &allowed) != 0) return;
  cpu_set_t elsewhere = allowed;
  CPU_CLR(cpu, &elsewhere);
  if (CPU_COUNT(&elsewhere) == 0) return;
  if (pthread_setaffinity_np(pthread_self(), sizeof elsewhere, &elsewhere) == 0) {  // migrates now
    pthread_setaffinity_np(pthread_self(), sizeof allowed, &allowed);
  }
}
#else
int CurrentCpu() { return -1; }
void MoveOffCpu(int) {}
#endif

}  // namespace magsim
