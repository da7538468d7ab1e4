// The text of an errno value for a message, with what a person needs to know that
// strerror does not say: EFBIG means the file-size limit (ulimit -f) was reached, since
// orchidc ignores SIGXFSZ to report it (DESIGN.md section 5: "SIGXFSZ is exit 74").
#pragma once

#include <string>

namespace orchid {

std::string errno_text(int err);

}  // namespace orchid
