#include "base/problems.h"

#include <algorithm>
#include <cstdio>

#include "base/quote.h"

namespace orchid {
namespace {

// How serious a kind is, for Problems::worst.
int rank(ProblemKind k) {
  switch (k) {
    case ProblemKind::ToolFailed: return 5;
    case ProblemKind::MissingTool: return 4;
    case ProblemKind::CannotOpen: return 3;
    case ProblemKind::Io: return 2;
    case ProblemKind::CannotCreate: return 1;
    case ProblemKind::BadInput: return 0;
  }
  return 0;
}

}  // namespace

std::string format_problem(const Problem& p) {
  std::string out;
  if (!p.file.empty()) {
    out += printable(p.file, kQuotedPathChars) + ":";
    if (p.line > 0) out += std::to_string(p.line) + ":" + std::to_string(p.column) + ":";
    out += " ";
  }
  out += "error: ";
  if (!p.component.empty()) out += "component " + quoted_input(p.component) + ": ";
  out += printable(p.message);  // escaped again, in case some text reached it unquoted
  return out;
}

std::string message_number(double x) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.3g", x);
  return buf;
}

void Problems::add(Problem p) {
  if (full()) {
    ++dropped_;
    if (rank(p.kind) > rank(worst_dropped_)) worst_dropped_ = p.kind;
    return;
  }
  list_.push_back(std::move(p));
}

void Problems::at(const SourceFile& source, std::size_t offset, std::string component, std::string message) {
  if (full()) {
    ++dropped_;
    return;
  }
  const auto lc = source.line_column(offset);
  add({ProblemKind::BadInput, source.path(), lc.line, lc.column, std::move(component), std::move(message)});
}

ProblemKind Problems::worst() const {
  ProblemKind worst = worst_dropped_;
  for (const Problem& p : list_)
    if (rank(p.kind) > rank(worst)) worst = p.kind;
  return worst;
}

}  // namespace orchid
