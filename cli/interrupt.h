#pragma once
// Ctrl-C, SIGTERM and SIGHUP. The signals are blocked in every thread and taken by one watcher
// thread, which may take locks: it removes the temporaries of unfinished outputs
// (output_transaction.h) without racing a commit. A command that reads the cancellation flag
// (interrupt_flag) stops at its next check (between sweeps, before its outputs are committed)
// and exits 130 with no output written; a second signal, or any signal to a command that never
// reads the flag, removes every temporary output and ends the process with 130 at once. SIGTERM
// and SIGHUP exit 130 too, so that a caller sees one code for "interrupted". A signal that comes
// while a commit is renaming waits for it: the outputs it put in place are then complete.
#include "vamir/strategy/strategy.h"

namespace vamir::cli {

/// Blocks SIGINT, SIGTERM and SIGHUP (those not ignored by the parent, as under nohup) and starts
/// the watcher. Call first in main, before any other thread exists, so that every thread
/// inherits the blocked signals.
void watch_interrupts();

/// The flag the first signal sets, for commands that check it; the call says the command does.
const CancelFlag* interrupt_flag();

/// Prints "vamir: interrupted; " and `consequence` as the one line on stderr, once per process
/// (the watcher and a command stopping at its check may both get there).
void print_interrupted(const char* consequence);

}  // namespace vamir::cli
