// Typed YAML configuration: every malformed, out-of-range or unknown key
// stops the program with an error naming file, key and line.
#include <gtest/gtest.h>

#include <fstream>

#include "swarm/common/config.hpp"

namespace swarm {
namespace {

struct ExampleParams {
  double mass_kg = 0.68;
  int rotors = 4;
  bool gusts = false;
  std::string name = "hummingbird";
  Eigen::Vector3d home = Eigen::Vector3d::Zero();
  enum class Mode { kA, kB } mode = Mode::kA;

  void load(const ConfigNode& n) {
    n.read("mass_kg", mass_kg, Bounds<double>{0.01, 50.0});
    n.read("rotors", rotors, Bounds<int>{3, 8});
    n.read("gusts", gusts);
    n.read("name", name);
    n.read("home", home);
    n.read_enum("mode", mode, {{"a", Mode::kA}, {"b", Mode::kB}});
    n.reject_unknown_keys();
  }
};

// Loads `yaml` into ExampleParams and returns the error message ("" if none).
std::string load_error(const std::string& yaml) {
  try {
    ExampleParams p;
    p.load(ConfigNode::from_string(yaml, "test.yaml"));
    return "";
  } catch (const ConfigError& e) {
    return e.what();
  }
}

TEST(Config, AbsentKeysKeepDefaults) {
  ExampleParams p;
  p.load(ConfigNode::from_string("{}", "test.yaml"));
  EXPECT_DOUBLE_EQ(p.mass_kg, 0.68);
  EXPECT_EQ(p.rotors, 4);
  EXPECT_EQ(p.name, "hummingbird");
}

TEST(Config, PresentKeysAreRead) {
  ExampleParams p;
  p.load(ConfigNode::from_string(
      "mass_kg: 1.5\nrotors: 6\ngusts: true\nname: x\nhome: [1, 2, 3]\nmode: b\n", "test.yaml"));
  EXPECT_DOUBLE_EQ(p.mass_kg, 1.5);
  EXPECT_EQ(p.rotors, 6);
  EXPECT_TRUE(p.gusts);
  EXPECT_EQ(p.name, "x");
  EXPECT_EQ(p.home, Eigen::Vector3d(1, 2, 3));
  EXPECT_EQ(p.mode, ExampleParams::Mode::kB);
}

TEST(Config, UnknownKeyIsNamed) {
  const std::string e = load_error("mass_kg: 1.0\nmas_kg: 2.0\n");
  EXPECT_NE(e.find("test.yaml"), std::string::npos) << e;
  EXPECT_NE(e.find("'mas_kg'"), std::string::npos) << e;
  EXPECT_NE(e.find("not a known parameter"), std::string::npos) << e;
  EXPECT_NE(e.find("line 2"), std::string::npos) << e;
}

// A list used as a key (found by the POI YAML fuzz target: it escaped as
// yaml-cpp's conversion error).
TEST(Config, AKeyThatIsNotANameIsRefused) {
  const std::string e = load_error("mass_kg: 1.0\n[1, 2]: 3\n");
  EXPECT_NE(e.find("test.yaml"), std::string::npos) << e;
  EXPECT_NE(e.find("line 2 must be a name"), std::string::npos) << e;
}

TEST(Config, WrongTypeIsNamed) {
  const std::string e = load_error("rotors: four\n");
  EXPECT_NE(e.find("'rotors'"), std::string::npos) << e;
  EXPECT_NE(e.find("must be an integer"), std::string::npos) << e;
  EXPECT_NE(e.find("'four'"), std::string::npos) << e;
  EXPECT_NE(load_error("mass_kg: [1, 2]\n").find("must be a number"), std::string::npos);
  EXPECT_NE(load_error("gusts: maybe\n").find("must be true or false"), std::string::npos);
  EXPECT_NE(load_error("home: [1, 2]\n").find("3 numbers"), std::string::npos);
}

TEST(Config, OutOfRangeIsNamed) {
  const std::string e = load_error("mass_kg: 80\n");
  EXPECT_NE(e.find("'mass_kg'"), std::string::npos) << e;
  EXPECT_NE(e.find("must be in [0.01, 50]"), std::string::npos) << e;
  EXPECT_NE(load_error("rotors: 2\n").find("'rotors'"), std::string::npos);
}

TEST(Config, NonFiniteNumbersAreRejected) {
  EXPECT_NE(load_error("mass_kg: .nan\n").find("finite"), std::string::npos);
  EXPECT_NE(load_error("mass_kg: .inf\n").find("finite"), std::string::npos);
  EXPECT_NE(load_error("home: [0, .nan, 0]\n").find("'home'"), std::string::npos);
}

TEST(Config, BadEnumListsTheChoices) {
  const std::string e = load_error("mode: c\n");
  EXPECT_NE(e.find("{a, b}"), std::string::npos) << e;
}

TEST(Config, NestedKeysShowTheirPath) {
  try {
    const ConfigNode root = ConfigNode::from_string("outer:\n  inner:\n    x: bad\n", "n.yaml");
    double x = 0;
    root.child("outer").child("inner").read("x", x);
    FAIL() << "no error";
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("'outer.inner.x'"), std::string::npos) << e.what();
  }
}

TEST(Config, RequiredKeyMissing) {
  const ConfigNode n = ConfigNode::from_string("a: 1\n", "r.yaml");
  double b = 0;
  try {
    n.require("b", b);
    FAIL() << "no error";
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("'b' is required"), std::string::npos) << e.what();
  }
}

TEST(Config, SyntaxErrorNamesFileAndLine) {
  try {
    ConfigNode::from_string("a: [1, 2\nb: 3\n", "s.yaml");
    FAIL() << "no error";
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("s.yaml: YAML syntax error at line"), std::string::npos)
        << e.what();
  }
}

TEST(Config, MissingFileIsNamed) {
  try {
    ConfigNode::load_file("/nonexistent/dir/x.yaml");
    FAIL() << "no error";
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent/dir/x.yaml"), std::string::npos);
  }
}

TEST(Config, ListOfMappingsNamesTheElement) {
  const ConfigNode n = ConfigNode::from_string("items:\n  - {a: 1}\n  - 5\n", "l.yaml");
  try {
    n.child_list("items");
    FAIL() << "no error";
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("'items[1]'"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace swarm
