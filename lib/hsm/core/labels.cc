#include "hsm/core/labels.h"

#include <set>

#include "hsm/core/error.h"

namespace hsm {

LabelSet::LabelSet(std::vector<std::string> names) : names_(std::move(names)) {
  HSM_CHECK(!names_.empty(), ConfigError, "a label set needs at least one label");
  std::set<std::string> seen;
  for (const auto& n : names_) {
    HSM_CHECK(!n.empty(), ConfigError, "a label set has an empty label name");
    HSM_CHECK(seen.insert(n).second, ConfigError, "label '", n, "' appears twice in the label set");
  }
}

LabelSet LabelSet::OfficeContexts() {
  return LabelSet({"concentrating", "tired", "relaxed", "napping", "social", "neutral"});
}

std::optional<int> LabelSet::Find(const std::string& name) const {
  for (int i = 0; i < size(); ++i)
    if (names_[i] == name) return i;
  return std::nullopt;
}

int LabelSet::Index(const std::string& name, const std::string& context) const {
  auto i = Find(name);
  if (!i) {
    std::string all;
    for (const auto& n : names_) all += (all.empty() ? "" : ", ") + n;
    throw DataError(context + "unknown label '" + name + "' (labels: " + all + ")");
  }
  return *i;
}

}  // namespace hsm
