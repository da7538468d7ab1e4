#include "base/errno_text.h"

#include <cerrno>
#include <cstring>

namespace orchid {

std::string errno_text(int err) {
  if (err == EFBIG) return std::string(std::strerror(err)) + ": the file-size limit (ulimit -f) was reached";
  return std::strerror(err);
}

}  // namespace orchid
