// The files a glTF names (buffer and image uris), read for tinygltf through the one door
// for input files (base/input_file.h, DESIGN.md section 5): inside the glTF's folder or
// an assets folder, regular files only, within what is left of the glTF's byte budget.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include "base/input_file.h"
#include "base/problems.h"

namespace orchid {

// What tinygltf's file callbacks (tinygltf::FsCallbacks) read through; their
// `user_data`. tinygltf is given an empty base folder, so each name it passes is the
// uri as the glTF spells it, already percent-decoded by tinygltf (decoding it again
// would turn "%252e%252e" into "..").
struct GltfUriReader {
  InputFolders folders;   // an empty `own` refuses every external file
  std::string gltf;       // the glTF's name, for messages
  std::size_t bytes_left; // for every file it names, together
  Problems problems;      // the first refusal, named after the glTF, quoting the uri
};

// FileExists: true, so that tinygltf asks gltf_uri_read, which says why a file is refused.
bool gltf_uri_exists(const std::string& name, void* reader);
// ExpandFilePath: the name as it is (no ~ or $VAR expansion).
std::string gltf_uri_expand(const std::string& name, void* reader);
// ReadWholeFile: read_inner_file within the budget. On a refusal, records the problem
// (the first only) and returns false with a short `err`.
bool gltf_uri_read(std::vector<unsigned char>* out, std::string* err, const std::string& name, void* reader);

}  // namespace orchid
