// Outputs that would destroy an input (DESIGN.md section 5: "An output that is the same
// file as an input is refused"), found by device and inode, not by name: `./doc.json`,
// a hard link or a symlink to the document are the document.
#pragma once

#include <string>
#include <vector>

namespace orchid::cli {

// Prints an error and returns kUsage (64) if an output (other than "-", standard output)
// is the same file as an input; else kOk. Call before anything is read or written. Names
// that do not exist yet are no one's input; an input that cannot be opened is for its
// reader to report.
//
// 64, not 73: the two names come from the command line, the refusal is decided before
// any work from it alone, and the fix is to change the command line, as with a --scene
// that names the output (cli/render.cpp). 73 says a file could not be created, which
// is not what happened.
int refuse_outputs_over_inputs(const char* command, const std::vector<std::string>& inputs,
                               const std::vector<std::string>& outputs);

}  // namespace orchid::cli
