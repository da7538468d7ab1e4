// tinygltf's file callbacks, through the one door for input files.
#include "export/gltf_uris.h"

namespace orchid {

bool gltf_uri_exists(const std::string&, void*) { return true; }

std::string gltf_uri_expand(const std::string& name, void*) { return name; }

bool gltf_uri_read(std::vector<unsigned char>* out, std::string* err, const std::string& name, void* user) {
  auto& reader = *static_cast<GltfUriReader*>(user);
  Problems problems;
  const std::optional<std::string> bytes =
      read_inner_file(name, "uri", reader.folders, reader.bytes_left, reader.gltf, problems);
  if (!bytes) {
    if (reader.problems.empty())
      for (const Problem& p : problems.list()) reader.problems.add(p);
    if (err) *err = "refused";
    return false;
  }
  reader.bytes_left -= bytes->size();
  out->assign(bytes->begin(), bytes->end());
  return true;
}

}  // namespace orchid
