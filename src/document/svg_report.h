// Where the SVG reader's problems go: the file, and a way to place a problem inside an
// attribute (an SvgSyntaxError's offset within the value, turned into the file's line
// and column of the offending command or number).
#pragma once

#include <cstddef>
#include <memory>
#include <string>
#include <utility>

#include "base/problems.h"
#include "base/quote.h"
#include "document/svg_syntax.h"
#include "document/xml_attributes.h"

namespace orchid {

struct SvgReport {
  const SourceFile& source;
  Problems& problems;
  std::shared_ptr<const SourceFile> shared;  // `source`, for readers that keep it (JSON inside the SVG)

  void at(std::size_t offset, const std::string& component, std::string message) const {
    problems.at(source, offset, component, std::move(message));
  }
  // "in NAME: MESSAGE" at the place in `a`'s value the error names.
  void syntax(const XmlAttribute& a, const SvgSyntaxError& e, const std::string& component) const {
    at(a.file_offset(e.offset), component, "in " + quoted_input(a.name) + ": " + e.message);
  }
};

}  // namespace orchid
