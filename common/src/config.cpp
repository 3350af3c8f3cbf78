#include "swarm/common/config.hpp"

#include <cmath>
#include <fstream>
#include <sstream>

namespace swarm {
namespace {

std::string describe(const YAML::Node& n) {
  if (n.IsNull()) return "null";
  if (n.IsScalar()) return "'" + n.Scalar() + "'";
  if (n.IsSequence()) return "a list";
  if (n.IsMap()) return "a mapping";
  return "an undefined value";
}

template <class T>
std::string bounds_text(Bounds<T> b) {
  std::ostringstream s;
  s << "[" << b.lo << ", " << b.hi << "]";
  return s.str();
}

}  // namespace

ConfigNode::ConfigNode(YAML::Node node, std::string file, std::string path)
    : node_(std::move(node)),
      file_(std::move(file)),
      path_(std::move(path)),
      consumed_(std::make_shared<std::set<std::string>>()) {}

ConfigNode ConfigNode::load_file(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw ConfigError(path + ": cannot open configuration file");
  std::stringstream text;
  text << in.rdbuf();
  return from_string(text.str(), path);
}

ConfigNode ConfigNode::from_string(const std::string& text, const std::string& origin) {
  YAML::Node root;
  try {
    root = YAML::Load(text);
  } catch (const YAML::Exception& e) {
    throw ConfigError(origin + ": YAML syntax error at line " + std::to_string(e.mark.line + 1) +
                      ", column " + std::to_string(e.mark.column + 1) + ": " + e.msg);
  }
  if (root.IsNull()) root = YAML::Node(YAML::NodeType::Map);
  if (!root.IsMap()) throw ConfigError(origin + ": top level must be a mapping of keys");
  return ConfigNode(root, origin, "");
}

std::string ConfigNode::full_key(const std::string& key) const {
  return path_.empty() ? key : path_ + "." + key;
}

std::string ConfigNode::where(const std::string& key) const {
  std::string w = file_ + ": key '" + full_key(key) + "'";
  YAML::Node n = node_[key];
  if (n.IsDefined() && n.Mark().line >= 0) w += " (line " + std::to_string(n.Mark().line + 1) + ")";
  return w;
}

void ConfigNode::fail(const std::string& key, const std::string& what) const {
  throw ConfigError(where(key) + " " + what);
}

bool ConfigNode::has(const std::string& key) const {
  // Asking for a key makes it a known parameter of this mapping, present or
  // not, so that reject_unknown_keys can list what was expected.
  consumed_->insert(key);
  return node_[key].IsDefined();
}

std::vector<std::string> ConfigNode::keys() const {
  std::vector<std::string> out;
  for (const auto& kv : node_) out.push_back(kv.first.as<std::string>());
  return out;
}

YAML::Node ConfigNode::lookup(const std::string& key) const {
  consumed_->insert(key);
  return node_[key];
}

ConfigNode ConfigNode::child(const std::string& key) const {
  auto c = optional_child(key);
  if (!c) fail(key, "is required but missing");
  return *c;
}

std::optional<ConfigNode> ConfigNode::optional_child(const std::string& key) const {
  if (!has(key)) return std::nullopt;
  YAML::Node n = lookup(key);
  if (n.IsNull()) n = YAML::Node(YAML::NodeType::Map);
  if (!n.IsMap()) fail(key, "must be a mapping, got " + describe(n));
  return ConfigNode(n, file_, full_key(key));
}

std::vector<ConfigNode> ConfigNode::child_list(const std::string& key) const {
  std::vector<ConfigNode> out;
  if (!has(key)) return out;
  YAML::Node n = lookup(key);
  if (!n.IsSequence()) fail(key, "must be a list, got " + describe(n));
  for (std::size_t i = 0; i < n.size(); ++i) {
    const std::string item_path = full_key(key) + "[" + std::to_string(i) + "]";
    if (!n[i].IsMap()) {
      throw ConfigError(file_ + ": key '" + item_path + "' must be a mapping, got " +
                        describe(n[i]));
    }
    out.push_back(ConfigNode(n[i], file_, item_path));
  }
  return out;
}

void ConfigNode::read(const std::string& key, double& value, Bounds<double> b) const {
  if (!has(key)) return;
  YAML::Node n = lookup(key);
  double v = 0.0;
  try {
    if (!n.IsScalar()) throw YAML::Exception(n.Mark(), "not a scalar");
    v = n.as<double>();
  } catch (const YAML::Exception&) {
    fail(key, "must be a number, got " + describe(n));
  }
  if (!std::isfinite(v)) fail(key, "must be finite, got " + describe(n));
  if (v < b.lo || v > b.hi) fail(key, "must be in " + bounds_text(b) + ", got " + describe(n));
  value = v;
}

void ConfigNode::read(const std::string& key, int& value, Bounds<int> b) const {
  if (!has(key)) return;
  YAML::Node n = lookup(key);
  long long v = 0;
  try {
    if (!n.IsScalar()) throw YAML::Exception(n.Mark(), "not a scalar");
    v = n.as<long long>();
  } catch (const YAML::Exception&) {
    fail(key, "must be an integer, got " + describe(n));
  }
  if (v < b.lo || v > b.hi) fail(key, "must be in " + bounds_text(b) + ", got " + describe(n));
  value = static_cast<int>(v);
}

void ConfigNode::read(const std::string& key, unsigned& value, Bounds<unsigned> b) const {
  if (!has(key)) return;
  YAML::Node n = lookup(key);
  long long v = -1;
  try {
    if (!n.IsScalar()) throw YAML::Exception(n.Mark(), "not a scalar");
    v = n.as<long long>();
  } catch (const YAML::Exception&) {
    fail(key, "must be a non-negative integer, got " + describe(n));
  }
  if (v < 0 || static_cast<unsigned long long>(v) < b.lo ||
      static_cast<unsigned long long>(v) > b.hi) {
    fail(key, "must be in " + bounds_text(b) + ", got " + describe(n));
  }
  value = static_cast<unsigned>(v);
}

void ConfigNode::read(const std::string& key, bool& value) const {
  if (!has(key)) return;
  YAML::Node n = lookup(key);
  try {
    if (!n.IsScalar()) throw YAML::Exception(n.Mark(), "not a scalar");
    value = n.as<bool>();
  } catch (const YAML::Exception&) {
    fail(key, "must be true or false, got " + describe(n));
  }
}

void ConfigNode::read(const std::string& key, std::string& value) const {
  if (!has(key)) return;
  YAML::Node n = lookup(key);
  if (!n.IsScalar()) fail(key, "must be a string, got " + describe(n));
  value = n.Scalar();
}

void ConfigNode::read(const std::string& key, std::vector<double>& value, Bounds<double> b) const {
  if (!has(key)) return;
  YAML::Node n = lookup(key);
  if (!n.IsSequence()) fail(key, "must be a list of numbers, got " + describe(n));
  std::vector<double> out;
  for (std::size_t i = 0; i < n.size(); ++i) {
    double v = 0.0;
    try {
      if (!n[i].IsScalar()) throw YAML::Exception(n[i].Mark(), "not a scalar");
      v = n[i].as<double>();
    } catch (const YAML::Exception&) {
      fail(key, "element " + std::to_string(i) + " must be a number, got " + describe(n[i]));
    }
    if (!std::isfinite(v) || v < b.lo || v > b.hi) {
      fail(key, "element " + std::to_string(i) + " must be finite and in " + bounds_text(b) +
                    ", got " + describe(n[i]));
    }
    out.push_back(v);
  }
  value = std::move(out);
}

void ConfigNode::read(const std::string& key, Eigen::Vector3d& value, Bounds<double> b) const {
  if (!has(key)) return;
  std::vector<double> v;
  read(key, v, b);
  if (v.size() != 3)
    fail(key,
         "must be a list of 3 numbers [x, y, z], got " + std::to_string(v.size()) + " elements");
  value = Eigen::Vector3d(v[0], v[1], v[2]);
}

void ConfigNode::reject_unknown_keys() const {
  for (const auto& kv : node_) {
    // A list or a mapping used as a key is not a parameter name.
    if (!kv.first.IsScalar()) {
      fail("(key)", "at line " + std::to_string(kv.first.Mark().line + 1) +
                        " must be a name, not a list or a mapping");
    }
    const std::string k = kv.first.Scalar();
    if (!consumed_->count(k)) {
      std::string known;
      for (const auto& c : *consumed_) known += (known.empty() ? "" : ", ") + c;
      fail(k, "is not a known parameter" +
                  (known.empty() ? std::string() : " (expected one of: " + known + ")"));
    }
  }
}

}  // namespace swarm
