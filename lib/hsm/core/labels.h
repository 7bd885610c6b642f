#pragma once
// Label sets: the categories of a context map (the thesis' six office contexts by default, or a
// dataset's own activities). A label set is data, so every algorithm works for any K.
#include <optional>
#include <string>
#include <vector>

namespace hsm {

class LabelSet {
 public:
  LabelSet() = default;
  // Names must be unique and non-empty; throws ConfigError otherwise.
  explicit LabelSet(std::vector<std::string> names);

  // concentrating, tired, relaxed, napping, social, neutral (thesis §2.1, six categories).
  static LabelSet OfficeContexts();

  int size() const { return static_cast<int>(names_.size()); }
  const std::string& name(int i) const { return names_.at(i); }
  const std::vector<std::string>& names() const { return names_; }
  std::optional<int> Find(const std::string& name) const;
  // Index of `name`; throws DataError naming `context` when absent.
  int Index(const std::string& name, const std::string& context = "") const;
  bool operator==(const LabelSet& o) const { return names_ == o.names_; }

 private:
  std::vector<std::string> names_;
};

}  // namespace hsm
