// Source files (byte offsets to lines and UTF-8 columns) and the problems found in them.
#include "document/source.h"

#include <algorithm>
#include <cstdio>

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

SourceFile::SourceFile(std::string path, std::string text) : path_(std::move(path)), text_(std::move(text)) {
  line_starts_.push_back(0);
  for (std::size_t i = 0; i < text_.size(); ++i)
    if (text_[i] == '\n') line_starts_.push_back(i + 1);
}

SourceFile::LineColumn SourceFile::line_column(std::size_t offset) const {
  offset = std::min(offset, text_.size());
  const auto it = std::upper_bound(line_starts_.begin(), line_starts_.end(), offset) - 1;
  std::size_t column = 1;
  std::size_t from = *it;
  if (from == 0 && text_.compare(0, 3, "\xEF\xBB\xBF") == 0) from = std::min<std::size_t>(3, offset);  // a UTF-8 BOM is no column
  for (std::size_t i = from; i < offset; ++i)
    if ((static_cast<unsigned char>(text_[i]) & 0xC0) != 0x80) ++column;  // skip UTF-8 continuation bytes
  return {static_cast<std::size_t>(it - line_starts_.begin()) + 1, column};
}

std::string format_problem(const Problem& p) {
  std::string out;
  if (!p.file.empty()) {
    out += p.file + ":";
    if (p.line > 0) out += std::to_string(p.line) + ":" + std::to_string(p.column) + ":";
    out += " ";
  }
  out += "error: ";
  if (!p.component.empty()) out += "component '" + p.component + "': ";
  out += p.message;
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
