// Writing outputs so that nothing is ever half-written (DESIGN.md section 5): each goes
// to a temporary file beside its target and is renamed into place only when every
// output of the command has been written. The temporary has a short name of its own
// (.orchidc-XXXXXX), so any target name the file system allows can be staged, and it is
// registered with base/cleanup.h from its creation to its rename, so a signal removes it.
#pragma once

#include <string>
#include <vector>

#include "base/problems.h"

namespace orchid {

class OutputSet {
 public:
  OutputSet() = default;
  OutputSet(const OutputSet&) = delete;
  OutputSet& operator=(const OutputSet&) = delete;
  ~OutputSet();  // removes temporaries that were not committed

  // Writes `bytes` to a temporary beside `path`. On failure adds a CannotCreate (the
  // folder is missing or not writable) or Io problem (a full disk, the file-size limit)
  // and returns false, and leaves nothing behind.
  bool stage(const std::string& path, const std::string& bytes, Problems& problems);
  // Renames every staged file into place. Files it replaces are first hard-linked
  // aside, so that if a rename fails part way the ones already replaced are put back:
  // false (with a problem), and every target as it was. Signals are held off while it
  // runs, so a signal never finds some outputs renamed and others not.
  bool commit(Problems& problems);
  // Removes every staged temporary.
  void discard();

 private:
  struct Staged {
    std::string temp, target;
    std::string backup;  // a hard link to the file `target` named before commit, if any
    int slot = -1;       // in base/cleanup.h's registry while `temp` exists
    bool existed = false;  // `target` named a file before commit
  };
  std::vector<Staged> staged_;
};

}  // namespace orchid
