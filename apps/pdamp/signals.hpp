#pragma once
// SIGINT and SIGTERM during a run: the first one sets a flag (the only thing the handler does);
// the study sees it at the end of the current drive cycle of every point in progress, which then
// writes a checkpoint (when the run keeps checkpoints, run.checkpoint_cycles/minutes) and stops;
// the finished points are already in the folder's journal, and the program exits non-zero saying
// how to resume. The handler is installed with SA_RESETHAND, so a second signal takes its default
// action and stops the program at once; result and checkpoint files are written atomically
// (a temporary file renamed when complete), so none is ever half-written.
#include <atomic>

namespace pdamp::cli {

// Installs the handlers and returns the flag: 0 until a signal arrives, then its number.
const std::atomic<int>& install_stop_handlers();

}  // namespace pdamp::cli
