#include "hsm/core/config.h"

#include <algorithm>

#include "hsm/core/file.h"
#include "hsm/core/json.h"

namespace hsm {

Config::Config() : Config(YAML::Node(YAML::NodeType::Map), "(defaults)", "") {}

Config::Config(YAML::Node node, std::string source, std::string path)
    : node_(std::move(node)),
      source_(std::move(source)),
      path_(std::move(path)),
      used_(std::make_shared<std::set<std::string>>()),
      children_(std::make_shared<std::vector<Config>>()) {}

Config Config::Parse(const std::string& text, const std::string& source) {
  // YAML is Unicode, and names from a config end up in JSON outputs.
  size_t bad = 0;
  if (!IsValidUtf8(text, &bad)) {
    const long line = 1 + std::count(text.begin(), text.begin() + bad, '\n');
    throw ConfigError(internal::Concat(source, ":", line, ": not valid UTF-8 (byte ", bad + 1,
                                       "); YAML files are UTF-8 text"));
  }
  YAML::Node n;
  try {
    n = YAML::Load(text);
  } catch (const YAML::Exception& e) {
    throw ConfigError(source + ": not valid YAML: " + e.what());
  }
  if (n.IsNull()) n = YAML::Node(YAML::NodeType::Map);
  HSM_CHECK(n.IsMap(), ConfigError, source, ": the top level must be a map of keys");
  CheckKeys(n, source);
  return Config(n, source, "");
}

void Config::CheckKeys(const YAML::Node& n, const std::string& source) {
  // Every reader takes a map's keys as names: a list or map as a key (YAML's "? " form) is
  // refused here once, with its line, instead of in each reader. Every scalar must be UTF-8 once
  // YAML's escapes are decoded ("\xff" in a quoted string is not): names end up in JSON files.
  if (n.IsScalar()) {
    HSM_CHECK(IsValidUtf8(n.Scalar()), ConfigError, source, ":", n.Mark().line + 1,
              ": a value that is not valid UTF-8 text once its escapes are decoded");
  } else if (n.IsMap()) {
    for (const auto& kv : n) {
      HSM_CHECK(kv.first.IsScalar(), ConfigError, source, ":", kv.first.Mark().line + 1,
                ": a key must be a plain name, not a list or a map");
      CheckKeys(kv.first, source);
      CheckKeys(kv.second, source);
    }
  } else if (n.IsSequence()) {
    for (const auto& e : n) CheckKeys(e, source);
  }
}

Config Config::LoadFile(const std::string& path) {
  try {
    return Parse(ReadTextFile(path), path);
  } catch (const IoError& e) {
    throw ConfigError(e.what());
  }
}

bool Config::Has(const std::string& key) const { return node_.IsMap() && node_[key]; }

std::string Config::Where(const std::string& key) const {
  return source_ + ": " + (path_.empty() ? "" : path_ + ".") + key + ": ";
}

std::string Config::Dump(const YAML::Node& n) {
  YAML::Emitter e;
  e << YAML::Flow << n;
  return e.c_str();
}

Config Config::Child(const std::string& key) const {
  used_->insert(key);
  YAML::Node n = Has(key) ? node_[key] : YAML::Node(YAML::NodeType::Map);
  if (n.IsNull()) n = YAML::Node(YAML::NodeType::Map);
  HSM_CHECK(n.IsMap(), ConfigError, Where(key), "must be a map of keys");
  Config c(n, source_, path_.empty() ? key : path_ + "." + key);
  children_->push_back(c);
  return c;
}

std::vector<Config> Config::List(const std::string& key) const {
  used_->insert(key);
  std::vector<Config> out;
  if (!Has(key)) return out;
  const YAML::Node n = node_[key];
  HSM_CHECK(n.IsSequence(), ConfigError, Where(key), "must be a list of maps");
  for (size_t i = 0; i < n.size(); ++i) {
    const std::string sub =
        (path_.empty() ? key : path_ + "." + key) + "[" + std::to_string(i) + "]";
    HSM_CHECK(n[i].IsMap(), ConfigError, source_, ": ", sub, ": must be a map of keys");
    Config c(n[i], source_, sub);
    children_->push_back(c);
    out.push_back(c);
  }
  return out;
}

void Config::Finish() const {
  if (node_.IsMap()) {
    for (const auto& kv : node_) {
      const std::string k = kv.first.as<std::string>();
      if (!used_->count(k)) {
        std::string known;
        for (const auto& u : *used_) known += (known.empty() ? "" : ", ") + u;
        throw ConfigError(Where(k) + "unknown key (known here: " + known + ")");
      }
    }
  }
  for (const auto& c : *children_) c.Finish();
}

}  // namespace hsm
