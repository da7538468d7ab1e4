// A whole input file in memory, and where its bytes stand: lines and columns, so that
// readers can keep byte offsets and messages can name line and column.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

namespace orchid {

// A whole input file in memory, with the byte offset of each line start.
class SourceFile {
 public:
  SourceFile(std::string path, std::string text);
  const std::string& path() const { return path_; }
  const std::string& text() const { return text_; }
  // 1-based line and column (columns count UTF-8 characters) of a byte offset.
  struct LineColumn {
    std::size_t line, column;
  };
  LineColumn line_column(std::size_t offset) const;

 private:
  std::string path_, text_;
  std::vector<std::size_t> line_starts_;
};

}  // namespace orchid
