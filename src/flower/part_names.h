// The names of a flower's parts: its document's components and the copies its mirrors
// and arranges make, checked in the operations' order before anything is built.
#pragma once

#include <array>
#include <cstddef>
#include <map>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "base/budget.h"
#include "base/problems.h"
#include "document/document.h"

namespace orchid {

// The most parts a flower has, its copies (mirror, arrange) included: as many as a
// document may have components (ReadLimits::max_components).
constexpr std::size_t kMaxParts = budget::kComponents;

// Where each part comes from: a component of the document, or a copy made by a mirror
// or an arrange.
struct Origin {
  std::string source;           // the component the part was built from
  const Operation* made_by = nullptr;
  int layer = 0;
};

// The parts in the order they appear, with their index by id.
struct PartNames {
  std::vector<std::pair<std::string, Origin>> parts;
  std::map<std::string, std::size_t> index;
};

// The ids an arrange gives its copies: the lateral sepals', left and right, and the
// petal's mirror's.
std::array<std::string, 3> arrange_copy_ids(const Operation& op, const ArrangeOp& arrange);

// Checks every operation's names in order, as the copies appear: each names a part that
// exists by then, a copy's id is new and valid, and folds and creases (which shape a
// flat layout) name a component of the document not yet copied. A flower has at most
// kMaxParts parts, copies included. nullopt if any problem.
std::optional<PartNames> check_names(const Document& doc, const std::vector<const Operation*>& all, Problems& problems);

}  // namespace orchid
