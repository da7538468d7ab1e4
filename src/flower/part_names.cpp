// Checking the names operations use and the copies they make, in order.
#include "flower/part_names.h"

#include <algorithm>
#include <set>
#include <variant>

#include "base/quote.h"
#include "document/format_limits.h"

namespace orchid {
namespace {

// "'a', 'b', 'c'", at most a dozen of them.
std::string some_ids(const PartNames& names) {
  std::string ids;
  const std::size_t shown = std::min<std::size_t>(names.parts.size(), 12);
  for (std::size_t i = 0; i < shown; ++i) ids += (i ? ", " : "") + quoted_input(names.parts[i].first);
  if (names.parts.size() > shown) ids += " and " + std::to_string(names.parts.size() - shown) + " more";
  return ids;
}

// The names so far, as the operations are read in order.
class NameCheck {
 public:
  NameCheck(const Document& doc, Problems& problems) : doc_(doc), problems_(problems) {
    for (const Component& c : doc.components) {
      names_.index[c.id] = names_.parts.size();
      names_.parts.push_back({c.id, Origin{c.id, nullptr, c.layer}});
    }
  }

  void check(const Operation& op) {
    Origin* subject = known(op, op.component, op.component_offset);
    if (!subject) return;
    if (op.shapes()) {
      if (subject->made_by)
        refuse(op, op.component_offset,
               quoted_input(op.component) + " is a copy of " + quoted_input(subject->source) + ": fold or crease " +
                   quoted_input(subject->source) + " before it is copied, and the copy has the fold too");
      else if (copied_.count(op.component))
        refuse(op, op.component_offset,
               quoted_input(op.component) + " was copied by an earlier mirror or arrange: list its folds and creases "
               "before that, so the copies have them too");
    } else if (const auto* mirror = std::get_if<MirrorOp>(&op.action)) {
      const Origin source = *subject;
      make(op, mirror->as, mirror->as_offset, source, "");
    } else if (const auto* arrange = std::get_if<ArrangeOp>(&op.action)) {
      const Origin sepal = *subject;
      Origin* petal = known(op, arrange->petal, arrange->petal_offset);
      if (!petal) return;
      if (arrange->petal == op.component) {
        refuse(op, arrange->petal_offset, "an arrange places a sepal and a petal: name two different parts");
        return;
      }
      const Origin petal_origin = *petal;
      const std::array<std::string, 3> ids = arrange_copy_ids(op, *arrange);
      const std::string why = "an arrange names its copies " + quoted_input(ids[0]) + ", " + quoted_input(ids[1]) +
                              " and " + quoted_input(ids[2]) + ", but ";
      make(op, ids[0], op.component_offset, sepal, why);
      make(op, ids[1], op.component_offset, sepal, why);
      make(op, ids[2], arrange->petal_offset, petal_origin, why);
    }
  }

  std::optional<PartNames> result() && {
    if (!ok_) return std::nullopt;
    return std::move(names_);
  }

 private:
  Origin* find(const std::string& id) {
    auto it = names_.index.find(id);
    return it == names_.index.end() ? nullptr : &names_.parts[it->second].second;
  }

  void refuse(const Operation& op, std::size_t at, const std::string& message) {
    op.problem(problems_, at, message);
    ok_ = false;
  }

  // The part `id` names by now, or nullptr with the problem placed at `at`.
  Origin* known(const Operation& op, const std::string& id, std::size_t at) {
    if (Origin* o = find(id)) return o;
    const bool copies = names_.parts.size() > doc_.components.size();
    refuse(op, at, "no component " + std::string(copies ? "or copy " : "") + quoted_input(id) + " " +
                       (copies ? "by this operation (there are " : "in the document (it has ") + some_ids(names_) + ")");
    return nullptr;
  }

  // A copy of `source` named `id`. `why` says where the copy's id comes from, for an
  // arrange, which names its own.
  void make(const Operation& op, const std::string& id, std::size_t at, const Origin& source, const std::string& why) {
    if (find(id)) return refuse(op, at, why + "there is already a component " + quoted_input(id));
    if (!is_component_id(id))
      return refuse(op, at, why + quoted_input(id) + " is longer than an id may be (" +
                                std::to_string(format::kMaxIdChars) + " characters): shorten the part's id");
    if (names_.parts.size() >= kMaxParts)
      return refuse(op, at, "a flower has at most " + std::to_string(kMaxParts) + " parts, copies included");
    copied_.insert(source.source);
    names_.index[id] = names_.parts.size();
    names_.parts.push_back({id, Origin{source.source, &op, source.layer}});
  }

  const Document& doc_;
  Problems& problems_;
  PartNames names_;
  std::set<std::string> copied_;  // sources of copies so far
  bool ok_ = true;
};

}  // namespace

std::array<std::string, 3> arrange_copy_ids(const Operation& op, const ArrangeOp& arrange) {
  return {op.component + std::string(format::kLeftSuffix), op.component + std::string(format::kRightSuffix),
          arrange.petal + std::string(format::kMirrorSuffix)};
}

std::optional<PartNames> check_names(const Document& doc, const std::vector<const Operation*>& all, Problems& problems) {
  NameCheck check(doc, problems);
  for (const Operation* op : all) check.check(*op);
  return std::move(check).result();
}

}  // namespace orchid
