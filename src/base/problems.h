// The problems found in inputs, the one way the library fails: every problem names its
// file, line, column and (where there is one) component, as DESIGN.md section 5 asks.
// The library never prints; the command line maps a problem's kind to its exit code.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include "base/source_file.h"

namespace orchid {

// What kind of failure a problem is; the command line maps each to an exit code.
enum class ProblemKind {
  BadInput,      // the data is wrong (65)
  CannotOpen,    // an input cannot be opened (66)
  CannotCreate,  // an output cannot be created (73)
  Io,            // reading or writing failed part way (74)
  MissingTool,   // a program orchidc runs is not installed (69)
  ToolFailed,    // a program orchidc runs failed on orchidc's own input: a bug (70)
};

struct Problem {
  ProblemKind kind = ProblemKind::BadInput;
  std::string file;  // empty when the problem is not about a file
  std::size_t line = 0, column = 0;  // 0 when there is no place in the file
  std::string component;             // the component's id, when the problem is in one
  std::string message;
};

// "FILE:LINE:COL: error: component 'ID': MESSAGE", leaving out what is unknown; the
// id quoted and cut (base/quote.h), since it may be any text of the input, and the
// file and message made printable: no control character or invalid UTF-8 reaches a
// terminal, and no message passes kMessageChars characters.
std::string format_problem(const Problem& p);

// A number for a message: three significant digits ("1e-05", "0.25", "2e+06").
std::string message_number(double x);

// Collects problems; the library never prints. Past `kMaxKept` problems are only
// counted, so that a file of a million mistakes neither floods the terminal nor costs
// a million line lookups.
class Problems {
 public:
  static constexpr std::size_t kMaxKept = 100;
  void add(Problem p);
  // A BadInput problem at a byte offset of `source`.
  void at(const SourceFile& source, std::size_t offset, std::string component, std::string message);
  bool empty() const { return list_.empty(); }
  bool full() const { return list_.size() >= kMaxKept; }
  std::size_t size() const { return list_.size() + dropped_; }  // kept and dropped
  std::size_t dropped() const { return dropped_; }
  const std::vector<Problem>& list() const { return list_; }
  // The most serious kind: cannot-open and I/O failures outrank bad data.
  ProblemKind worst() const;

 private:
  std::vector<Problem> list_;
  std::size_t dropped_ = 0;
  ProblemKind worst_dropped_ = ProblemKind::BadInput;
};

}  // namespace orchid
