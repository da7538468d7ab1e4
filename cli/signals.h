// What orchidc does when a signal would end it (DESIGN.md section 5): it stops POV-Ray,
// removes its staged outputs and temporary folders (base/cleanup.h) and dies by the same
// signal, so the shell sees 128+N; and it ignores SIGXFSZ, so that a file-size limit
// (ulimit -f) is a write error it reports (exit 74) rather than a silent death.
#pragma once

namespace orchid::cli {

// Call first thing in main, in the main thread, before any file is staged.
void install_signal_handlers();

}  // namespace orchid::cli
