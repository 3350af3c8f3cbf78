// Typed, validated YAML configuration.
//
// Parameter structs keep their defaults in member initialisers and read
// themselves from a ConfigNode:
//
//   struct HoverParams {
//     double mass_kg = 0.68;
//     void load(const ConfigNode& n) {
//       n.read("mass_kg", mass_kg, Bounds<double>{0.01, 50.0});
//       n.reject_unknown_keys();
//     }
//   };
//
// A key that is present but malformed, out of range, or unknown stops the
// program with a ConfigError naming the file, the key path and the line. A key
// that is absent keeps its documented default; `require` makes a key
// mandatory. There is no other fallback.
#pragma once

#include <yaml-cpp/yaml.h>

#include <Eigen/Core>
#include <limits>
#include <map>
#include <memory>
#include <optional>
#include <set>
#include <stdexcept>
#include <string>
#include <vector>

namespace swarm {

class ConfigError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Inclusive bounds of a numeric parameter.
template <class T>
struct Bounds {
  T lo = std::numeric_limits<T>::lowest();
  T hi = std::numeric_limits<T>::max();
};

class ConfigNode {
 public:
  // Parses a YAML file; throws ConfigError naming the file on I/O or syntax
  // errors. The top level must be a mapping.
  static ConfigNode load_file(const std::string& path);
  // Parses YAML text; `origin` names it in error messages.
  static ConfigNode from_string(const std::string& text, const std::string& origin);

  // A sub-mapping. `child` requires it; `optional_child` returns nullopt when
  // the key is absent.
  ConfigNode child(const std::string& key) const;
  std::optional<ConfigNode> optional_child(const std::string& key) const;
  // Elements of a sequence of mappings (e.g. a list of obstacles).
  std::vector<ConfigNode> child_list(const std::string& key) const;

  bool has(const std::string& key) const;
  std::vector<std::string> keys() const;

  // Optional keys: if present, parse into `value` (checking bounds); if
  // absent, leave `value` untouched (its default).
  void read(const std::string& key, double& value, Bounds<double> b = {}) const;
  void read(const std::string& key, int& value, Bounds<int> b = {}) const;
  void read(const std::string& key, unsigned& value, Bounds<unsigned> b = {}) const;
  void read(const std::string& key, bool& value) const;
  void read(const std::string& key, std::string& value) const;
  void read(const std::string& key, Eigen::Vector3d& value, Bounds<double> b = {}) const;
  void read(const std::string& key, std::vector<double>& value, Bounds<double> b = {}) const;
  // An enumeration spelled as one of the names in `names`.
  template <class E>
  void read_enum(const std::string& key, E& value, const std::map<std::string, E>& names) const;

  // Mandatory keys: like read, but absence is an error.
  template <class T, class... B>
  void require(const std::string& key, T& value, B... bounds) const {
    if (!has(key)) fail(key, "is required but missing");
    read(key, value, bounds...);
  }

  // Throws if the mapping holds a key no read/child call asked for: a typo
  // must not silently fall back to a default.
  void reject_unknown_keys() const;

  // "file.yaml: key 'a.b.c' (line 12)"; used in every error message.
  std::string where(const std::string& key) const;
  [[noreturn]] void fail(const std::string& key, const std::string& what) const;

  const std::string& file() const { return file_; }
  const std::string& path() const { return path_; }

 private:
  ConfigNode(YAML::Node node, std::string file, std::string path);
  YAML::Node lookup(const std::string& key) const;  // marks the key consumed
  std::string full_key(const std::string& key) const;

  YAML::Node node_;
  std::string file_;
  std::string path_;  // dotted path of this mapping from the document root
  std::shared_ptr<std::set<std::string>> consumed_;
};

template <class E>
void ConfigNode::read_enum(const std::string& key, E& value,
                           const std::map<std::string, E>& names) const {
  if (!has(key)) return;
  std::string text;
  read(key, text);
  auto it = names.find(text);
  if (it == names.end()) {
    std::string allowed;
    for (const auto& [name, unused] : names) allowed += (allowed.empty() ? "" : ", ") + name;
    fail(key, "must be one of {" + allowed + "}, got '" + text + "'");
  }
  value = it->second;
}

}  // namespace swarm
