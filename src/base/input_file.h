// The one door through which orchidc reads input files (DESIGN.md section 5): a file
// named on the command line (a document, an ops file, a glTF or GLB, a PNG) and a file
// named inside one (a glTF buffer or image uri; later textures, SVG hrefs, gallery
// items). Every reader goes through here, so every reader gets the same rules: only
// regular files, never a blocking open, a stated size limit checked before anything is
// read, and names found inside an input kept inside that input's folder.
// tests/include_graph_test.py keeps every other file of src/ and cli/ from opening inputs.
#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include "base/problems.h"

namespace orchid {

// Reads the whole file at `path`. It is opened without blocking (a FIFO with no writer or
// a device never hangs) and must be a regular file: otherwise, or when it cannot be
// opened, a CannotOpen problem ("cannot open: ..."). A file over `max_bytes` is a
// BadInput problem naming its size and the limit, refused before a byte is read; a read
// that fails part way is an Io problem. Problems name `path`.
std::optional<std::string> read_input_file(const std::string& path, std::size_t max_bytes, Problems& problems);

// Where the names found inside one input may lead: the input's own folder, and the
// folders `--assets DIR` adds. An empty `own` means no name inside the input is read.
struct InputFolders {
  std::string own;                  // the input's folder ("." for a file in the working folder)
  std::vector<std::string> assets;  // more folders names may lead into
};

// The folders of the input at `path`: its own folder, and `assets`.
InputFolders folders_of(const std::string& path, std::vector<std::string> assets = {});

// Where a name found inside an input leads, or why it may not be followed.
struct InnerPath {
  std::string path;         // the file's real path (no symbolic link left), when it may be read
  ProblemKind kind = ProblemKind::BadInput;
  std::string refusal;      // empty when `path` may be read: "is an absolute path", ...
};

// Resolves `name`, a relative path already decoded from its container's syntax (see
// percent_decode), against `folders.own`. Refused (BadInput): an empty name, an absolute
// path, a `..` component, a name that is or ends in a folder (`.`, `a/`), a NUL or other
// control character, and a name whose real path (symbolic links followed) is inside
// neither `folders.own` nor an assets folder. A name that leads nowhere is CannotOpen.
InnerPath resolve_inner_name(const std::string& name, const InputFolders& folders);

// Reads the file a name found inside `input` leads to: resolve_inner_name, then
// read_input_file with `max_bytes`. Problems name `input` and quote the name as found,
// cut (`what` says what it is: "buffer uri").
std::optional<std::string> read_inner_file(const std::string& name, const std::string& what,
                                           const InputFolders& folders, std::size_t max_bytes,
                                           const std::string& input, Problems& problems);

// Percent-decodes the path of a URI reference (RFC 3986 section 2.1; glTF uris are
// URI references): "a%20b" -> "a b". nullopt when an escape is not two hex digits.
std::optional<std::string> percent_decode(const std::string& uri);

}  // namespace orchid
