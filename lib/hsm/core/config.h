#pragma once
// Strict YAML configuration: every key that a reader does not ask for is an error, so a typo
// never falls back silently to a default. Errors name the file and the key path.
#include <yaml-cpp/yaml.h>

#include <memory>
#include <set>
#include <string>
#include <vector>

#include "hsm/core/error.h"

namespace hsm {

class Config {
 public:
  // An empty configuration (every Get keeps its default).
  Config();
  // Loads a YAML file whose top level is a map (an empty file is an empty map).
  static Config LoadFile(const std::string& path);
  // Parses YAML text; `source` names it in errors.
  static Config Parse(const std::string& text, const std::string& source);

  bool Has(const std::string& key) const;
  // Reads `key` into *out when present (marks it used); throws ConfigError on a wrong type.
  template <typename T>
  bool Get(const std::string& key, T* out) const {
    used_->insert(key);
    if (!node_.IsMap() || !node_[key]) return false;
    try {
      *out = node_[key].as<T>();
    } catch (const YAML::Exception&) {
      throw ConfigError(Where(key) + "has the wrong type (value: " + Dump(node_[key]) + ")");
    }
    return true;
  }
  // Sub-map `key` (empty when absent); throws if present and not a map.
  Config Child(const std::string& key) const;
  // Sequence of maps `key` (empty when absent), each checked by Finish() like a Child().
  std::vector<Config> List(const std::string& key) const;
  // Throws ConfigError listing keys of this map and of every Child() taken that no reader used.
  void Finish() const;
  const YAML::Node& node() const { return node_; }
  // "file: path.key: " prefix for errors about `key`.
  std::string Where(const std::string& key) const;

 private:
  Config(YAML::Node node, std::string source, std::string path);
  static std::string Dump(const YAML::Node& n);
  // ConfigError unless every key of every map under n is a scalar.
  static void CheckKeys(const YAML::Node& n, const std::string& source);

  YAML::Node node_;
  std::string source_, path_;
  std::shared_ptr<std::set<std::string>> used_;
  std::shared_ptr<std::vector<Config>> children_;
};

}  // namespace hsm
