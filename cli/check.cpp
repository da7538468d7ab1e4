// orchidc check DOC: validate only; every problem is printed, nothing is written.
#include <cstdio>

#include "base/quote.h"
#include "commands.h"
#include "load_flower.h"
#include "report.h"

namespace orchid::cli {

int run_check(const CheckArgs& args) {
  Problems problems;
  auto flower = load_flower(args.document, args.ops, problems);
  const int code = report(problems);
  if (code == kOk && flower)
    std::printf("%s: ok (%zu component%s)\n", printable(args.document, kQuotedPathChars).c_str(), flower->parts.size(),
                flower->parts.size() == 1 ? "" : "s");
  return code;
}

}  // namespace orchid::cli
