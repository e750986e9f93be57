// granlab's HDF5 calls leave the program's HDF5 error handler as they found it (a host that
// prints HDF5's messages, or counts them, keeps doing so), print nothing through it
// themselves, and report a failure as granlab's error naming the file.
#include "core/h5_util.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>

#include "core/errors.h"

namespace granlab::h5 {
namespace {

namespace fs = std::filesystem;

struct Handler {
  H5E_auto2_t func = nullptr;
  void* data = nullptr;
};
Handler current_handler() {
  Handler h;
  H5Eget_auto2(H5E_DEFAULT, &h.func, &h.data);
  return h;
}

int g_printed = 0;
herr_t count_prints(hid_t, void*) {
  ++g_printed;
  return 0;
}

struct Scratch {
  fs::path dir = fs::temp_directory_path() / ("granlab_h5_" + std::to_string(::getpid()));
  Scratch() { fs::create_directories(dir); }
  ~Scratch() { fs::remove_all(dir); }
  std::string path(const std::string& name) const { return (dir / name).string(); }
};

// Writes a file, reads it back, reads a dataset it lacks and opens a text file as HDF5;
// returns the two failures' messages.
std::pair<std::string, std::string> write_read_and_fail(const Scratch& s) {
  const std::string good = s.path("good.h5"), text = s.path("not_hdf5.h5");
  write_atomically(good, [](hid_t f) { write(f, "x", std::vector<double>{1, 2, 3}, {"m", "test values"}); });
  std::string missing, not_hdf5;
  {
    const File f{open_read(good)};
    EXPECT_EQ(read<double>(f.id, "x"), (std::vector<double>{1, 2, 3}));
    try {
      read<double>(f.id, "nosuch");
    } catch (const std::runtime_error& e) {
      missing = e.what();
    }
  }
  std::ofstream(text) << "plain text, not HDF5\n";
  try {
    File f{open_read(text)};
  } catch (const std::runtime_error& e) {
    not_hdf5 = e.what();
    EXPECT_NE(dynamic_cast<const InputError*>(&e), nullptr) << "bad input, exit 2: " << not_hdf5;
  }
  return {missing, not_hdf5};
}

TEST(H5Util, TheProgramsOwnHandlerIsKeptAndNeverCalled) {
  const Handler saved = current_handler();
  int tag = 0;
  H5Eset_auto2(H5E_DEFAULT, count_prints, &tag);
  g_printed = 0;
  const Scratch s;
  const auto [missing, not_hdf5] = write_read_and_fail(s);
  const Handler after = current_handler();
  H5Eset_auto2(H5E_DEFAULT, saved.func, saved.data);
  EXPECT_EQ(after.func, &count_prints);
  EXPECT_EQ(after.data, &tag);
  EXPECT_EQ(g_printed, 0);  // granlab's failures are its exceptions, not HDF5's printout
  EXPECT_NE(missing.find(s.path("good.h5")), std::string::npos) << missing;
  EXPECT_NE(missing.find("nosuch"), std::string::npos) << missing;
  EXPECT_NE(not_hdf5.find(s.path("not_hdf5.h5") + " as HDF5 ("), std::string::npos) << not_hdf5;
}

TEST(H5Util, HDF5sDefaultHandlerIsLeftOn) {
  const Handler before = current_handler();
  ASSERT_NE(before.func, nullptr);  // HDF5's default: print the stack
  const Scratch s;
  const auto [missing, not_hdf5] = write_read_and_fail(s);
  const Handler after = current_handler();
  EXPECT_EQ(after.func, before.func);
  EXPECT_EQ(after.data, before.data);
  EXPECT_FALSE(missing.empty());
  EXPECT_NE(not_hdf5.find(s.path("not_hdf5.h5")), std::string::npos) << not_hdf5;
}

TEST(H5Util, QuietErrorsNestsAndRestores) {
  const Handler before = current_handler();
  {
    const QuietErrors outer;
    EXPECT_EQ(current_handler().func, nullptr);
    {
      const QuietErrors inner;
      EXPECT_EQ(current_handler().func, nullptr);
    }
    EXPECT_EQ(current_handler().func, nullptr);
  }
  EXPECT_EQ(current_handler().func, before.func);
  EXPECT_EQ(current_handler().data, before.data);
}

}  // namespace
}  // namespace granlab::h5
