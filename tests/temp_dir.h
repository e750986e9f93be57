// A directory of the test's own under the system temp directory (mkdtemp: a fresh name,
// readable only by its owner), removed with everything in it when the object goes. CTest
// runs every test in a process of its own, so a function-static TempDir is one test's.
#pragma once
#include <cstdlib>
#include <filesystem>
#include <stdexcept>
#include <string>
#include <system_error>

namespace granlab::testing {

class TempDir {
 public:
  TempDir() {
    std::string tmpl = (std::filesystem::temp_directory_path() / "granlab_test.XXXXXX").string();
    if (!::mkdtemp(tmpl.data())) throw std::runtime_error("TempDir: mkdtemp failed for " + tmpl);
    path_ = tmpl;
  }
  ~TempDir() {
    std::error_code ec;
    std::filesystem::remove_all(path_, ec);
  }
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;
  const std::filesystem::path& path() const { return path_; }
  std::string file(const std::string& name) const { return (path_ / name).string(); }

 private:
  std::filesystem::path path_;
};

// The running test's own directory, made on first use.
inline const TempDir& test_dir() {
  static const TempDir dir;
  return dir;
}

}  // namespace granlab::testing
