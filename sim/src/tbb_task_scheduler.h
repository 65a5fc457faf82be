#pragma once
// Internal (not installed): Bullet's task scheduler backed by TBB, for the thread-safe Bullet
// build (BT_THREADSAFE, SSV_BULLET=source). One process-wide instance; it runs Bullet's
// parallel loops (btParallelFor, btParallelSum) in the TBB arena the caller is in, so each
// sim::World steps inside its own arena of `threads` workers.
#include <LinearMath/btThreads.h>

#if BT_THREADSAFE

namespace ssv::sim::detail {

/// Installs the TBB scheduler as Bullet's (btSetTaskScheduler) on the first call and returns it.
/// The first call must come from the thread Bullet counts as its main one (thread index 0: the
/// first thread that asked Bullet for a thread index, in practice the first to build a World);
/// SSV_ASSERT otherwise.
btITaskScheduler* installTbbTaskScheduler();

}  // namespace ssv::sim::detail

#endif
