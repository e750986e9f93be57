// The one TOML reader: its error format names the file, the key, the value and what is allowed.
#include "core/toml_input.h"

#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <fstream>

#include "core/errors.h"
#include "tests/temp_dir.h"

namespace granlab::input {
namespace {

std::string write(const std::string& name, const std::string& text) {
  const std::string path = granlab::testing::test_dir().file(name);
  std::ofstream(path) << text;
  return path;
}

template <typename F>
std::string error_of(F&& f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.what();
  }
  ADD_FAILURE() << "no InputError";
  return "";
}

TEST(TomlInput, OverridesAreReadAsTomlValues) {
  const std::string path = write("ov.toml", "[a]\nx = 1.0\n");
  const toml::table t = read_toml_file(path, "scene", {"a.x=2.5", "a.b.c=true", "a.s=text"});
  EXPECT_EQ(t["a"]["x"].value<double>(), 2.5);
  EXPECT_EQ(t["a"]["b"]["c"].value<bool>(), true);
  EXPECT_EQ(t["a"]["s"].value<std::string>(), "text");
  EXPECT_NE(error_of([&] { read_toml_file(path, "scene", {"nokey"}); }).find("expected key=value"), std::string::npos);
  EXPECT_NE(error_of([&] { read_toml_file(path, "scene", {"a.x.y=1"}); }).find("'x' is not a table"), std::string::npos);
  std::remove(path.c_str());
}

TEST(TomlInput, MissingDirectoryAndMalformedFilesAreNamed) {
  EXPECT_NE(error_of([] { read_toml_file("/nonexistent/x.toml", "scene"); }).find("cannot open the scene file"),
            std::string::npos);
  const std::string dir = std::filesystem::temp_directory_path().string();
  EXPECT_NE(error_of([&] { read_toml_file(dir, "study"); }).find("is a directory"), std::string::npos);
  const std::string bad = write("bad.toml", "[a\nx = 1");
  const std::string m = error_of([&] { read_toml_file(bad, "scene"); });
  EXPECT_NE(m.find(bad + ":1:"), std::string::npos) << m;
  EXPECT_NE(m.find("malformed TOML"), std::string::npos) << m;
  std::remove(bad.c_str());
}

TEST(TomlInput, RangeTypeChoiceAndUnknownKeyMessages) {
  const std::string path = write("keys.toml", "[t]\nr = -2.0\ni = 1.5\nc = \"blue\"\nextra = 1\n");
  const toml::table root = read_toml_file(path, "scene");
  TableReader top(path, &root, "");
  TableReader r(path, top.table("t"), "t");
  std::string m = error_of([&] { r.real("r", 0, 0, 1, true); });
  EXPECT_NE(m.find(path + ": key 't.r': value -2 is out of range; allowed: (0, 1]"), std::string::npos) << m;
  m = error_of([&] { r.integer("i", 0, 0, 10); });
  EXPECT_NE(m.find("key 't.i': expected an integer"), std::string::npos) << m;
  m = error_of([&] { r.choice("c", "red", {"red", "green"}); });
  EXPECT_NE(m.find("value \"blue\" is not allowed; allowed: \"red\", \"green\""), std::string::npos) << m;
  EXPECT_EQ(r.real("absent", 0.5, 0, 1), 0.5);
  m = error_of([&] { r.finish(); });
  EXPECT_NE(m.find("unknown key 't.extra'"), std::string::npos) << m;
  std::remove(path.c_str());
}

}  // namespace
}  // namespace granlab::input
