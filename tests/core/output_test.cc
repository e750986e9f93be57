// Output checks refuse before any work, and temporaries never outlive a failed or
// interrupted write.
#include "core/output.h"

#include <gtest/gtest.h>
#include <signal.h>

#include <filesystem>
#include <fstream>
#include <functional>
#include <iterator>
#include <unistd.h>

#include "core/errors.h"
#include "core/interrupt.h"

namespace granlab::output {
namespace {

namespace fs = std::filesystem;

std::string error_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

struct Scratch {
  fs::path dir = fs::temp_directory_path() / ("granlab_out_" + std::to_string(::getpid()));
  Scratch() { fs::create_directories(dir); }
  ~Scratch() { fs::remove_all(dir); }
  std::string file(const std::string& name, const std::string& text = "x") const {
    std::ofstream((dir / name).string()) << text;
    return (dir / name).string();
  }
};

TEST(Output, AnInputIsNeverAnOutput) {
  Scratch s;
  const std::string in = s.file("scene.toml");
  EXPECT_NE(error_of([&] { check_file("--out", in, {in}); }).find("is the input"), std::string::npos);
  // The same file spelt another way.
  const std::string other = (s.dir / "." / "scene.toml").string();
  EXPECT_NE(error_of([&] { check_file("--out", other, {in}); }).find("is the input"), std::string::npos);
  EXPECT_EQ(error_of([&] { check_file("--out", (s.dir / "new.h5").string(), {in}); }), "");
}

TEST(Output, FoldersFilesAndUnwritablePlacesAreRefusedByName) {
  Scratch s;
  const std::string file = s.file("plain");
  EXPECT_NE(error_of([&] { check_file("--out", s.dir.string(), {}); }).find("is a directory"), std::string::npos);
  EXPECT_NE(error_of([&] { check_file("--out", file + "/x.h5", {}); }).find("is not a folder"), std::string::npos);
  EXPECT_NE(error_of([&] { check_file("--out", (s.dir / "no/such/x.h5").string(), {}); }).find("does not exist"),
            std::string::npos);
  EXPECT_NE(error_of([&] { check_dir("--out", file, {}); }).find("is not a folder"), std::string::npos);
  EXPECT_NE(error_of([&] { check_dir("--out", file + "/sub", {}); }).find("is not a folder"), std::string::npos);
  EXPECT_EQ(error_of([&] { check_dir("--out", (s.dir / "a/b").string(), {}); }), "");
  // /proc takes no new file, not even from root.
  EXPECT_NE(error_of([&] { check_file("--out", "/proc/x.h5", {}); }).find("not writable"), std::string::npos);
}

TEST(Output, TempFileIsRemovedUnlessCommitted) {
  Scratch s;
  const std::string target = (s.dir / "out.json").string();
  std::string tmp;
  {
    TempFile t(target);
    tmp = t.path();
    std::ofstream(tmp) << "partial";
  }
  EXPECT_FALSE(fs::exists(tmp));
  EXPECT_FALSE(fs::exists(target));
  {
    TempFile t(target);
    std::ofstream(t.path()) << "whole";
    t.commit();
  }
  EXPECT_TRUE(fs::exists(target));
  EXPECT_FALSE(fs::exists(tmp));
}

// Two writers of one target at once in one process (runs side by side writing the same cached
// sample) each get their own temporary, and the last commit leaves a whole file.
TEST(Output, TempFilesOfOneTargetAtOnceAreDistinct) {
  Scratch s;
  const std::string target = (s.dir / "sample.h5").string();
  TempFile a(target), b(target);
  EXPECT_NE(a.path(), b.path());
  std::ofstream(a.path()) << "a";
  std::ofstream(b.path()) << "b";
  a.commit();
  b.commit();
  std::ifstream in(target);
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  EXPECT_EQ(text, "b");
}

TEST(Interrupt, ASignalStopsAtTheNextCheckAndUnwindsTheTemporaries) {
  Scratch s;
  interrupt::install_handlers();
  const std::string target = (s.dir / "run.h5").string();
  std::string tmp;
  int caught = 0;
  try {
    TempFile t(target);
    tmp = t.path();
    std::ofstream(tmp) << "partial";
    interrupt::check("step 0");  // nothing pending yet
    ::raise(SIGTERM);
    interrupt::check("step 1");
    ADD_FAILURE() << "check did not throw";
  } catch (const interrupt::Interrupted& e) {
    caught = e.signal;
    EXPECT_NE(std::string(e.what()).find("SIGTERM received; stopped at step 1"), std::string::npos) << e.what();
  }
  interrupt::clear();
  EXPECT_EQ(caught, SIGTERM);
  EXPECT_FALSE(fs::exists(tmp));
  EXPECT_FALSE(fs::exists(target));
}

}  // namespace
}  // namespace granlab::output
