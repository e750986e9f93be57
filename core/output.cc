#include "core/output.h"

#include <atomic>

#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <stdexcept>

#include "core/errors.h"
#include "core/interrupt.h"

namespace granlab::output {

namespace fs = std::filesystem;

namespace {

[[noreturn]] void refuse(const std::string& option, const std::string& path, const std::string& why) {
  throw InputError(option + " '" + path + "': " + why);
}

void check_not_input(const std::string& option, const std::string& path, const std::vector<std::string>& inputs) {
  for (const auto& in : inputs)
    if (same_file(path, in)) refuse(option, path, "is the input '" + in + "'; allowed: a path that is not an input");
}

// Permission bits are not the whole answer (root passes every access() check, and /proc or a
// read-only mount refuse files anyway): a probe file is created and removed at once.
bool writable_dir(const fs::path& dir) {
  if (::access(dir.c_str(), W_OK | X_OK) != 0) return false;
  const fs::path probe = dir / (".granlab-probe." + std::to_string(::getpid()));
  std::FILE* f = std::fopen(probe.c_str(), "wb");
  if (!f) return false;
  std::fclose(f);
  std::remove(probe.c_str());
  return true;
}

}  // namespace

bool same_file(const std::string& a, const std::string& b) {
  std::error_code ec;
  if (fs::exists(a, ec) && fs::exists(b, ec)) return fs::equivalent(a, b, ec);
  return fs::weakly_canonical(a, ec) == fs::weakly_canonical(b, ec);
}

void check_file(const std::string& option, const std::string& path, const std::vector<std::string>& inputs) {
  if (path.empty()) refuse(option, path, "empty; allowed: a file path");
  std::error_code ec;
  if (fs::is_directory(path, ec)) refuse(option, path, "is a directory; allowed: a file path");
  check_not_input(option, path, inputs);
  fs::path dir = fs::path(path).parent_path();
  if (dir.empty()) dir = ".";
  if (!fs::exists(dir, ec)) refuse(option, path, "its folder '" + dir.string() + "' does not exist");
  if (!fs::is_directory(dir, ec)) refuse(option, path, "'" + dir.string() + "' is not a folder");
  if (!writable_dir(dir)) refuse(option, path, "its folder '" + dir.string() + "' is not writable");
  if (fs::exists(path, ec) && !fs::is_regular_file(path, ec))
    refuse(option, path, "exists and is not a regular file; allowed: a new or a regular file");
}

void check_dir(const std::string& option, const std::string& path, const std::vector<std::string>& inputs) {
  if (path.empty()) refuse(option, path, "empty; allowed: a folder path");
  std::error_code ec;
  check_not_input(option, path, inputs);
  fs::path p = fs::absolute(path, ec);
  if (fs::exists(p, ec) && !fs::is_directory(p, ec)) refuse(option, path, "exists and is not a folder");
  while (!p.empty() && !fs::exists(p, ec)) p = p.parent_path();
  if (!fs::is_directory(p, ec)) refuse(option, path, "'" + p.string() + "' is in the way and is not a folder");
  if (!writable_dir(p)) refuse(option, path, "'" + p.string() + "' is not writable");
}

TempFile::TempFile(std::string target) : target_(std::move(target)) {
  // PID, and a thread's own serial number after the first, so that two runs side by side in one
  // process (ensemble/ensemble.h) writing the same target (a cached sample) never share one.
  static std::atomic<unsigned> serial{0};
  const unsigned k = serial.fetch_add(1);
  tmp_ = target_ + ".tmp." + std::to_string(::getpid()) + (k ? "." + std::to_string(k) : "");
  interrupt::register_temporary(tmp_);
}

TempFile::~TempFile() {
  interrupt::unregister_temporary(tmp_);
  if (!committed_) std::remove(tmp_.c_str());
}

void TempFile::commit() {
  std::error_code ec;
  fs::rename(tmp_, target_, ec);
  if (ec) throw std::runtime_error("cannot rename " + tmp_ + " to " + target_ + ": " + ec.message());
  committed_ = true;
  interrupt::unregister_temporary(tmp_);
}

void write_text(const std::string& path, const std::string& text) {
  TempFile tmp(path);
  {
    std::ofstream out(tmp.path(), std::ios::binary | std::ios::trunc);
    if (!out) throw std::runtime_error(path + ": cannot write (temporary file " + tmp.path() + ")");
    out << text;
    out.flush();
    if (!out) throw std::runtime_error(path + ": write failed (temporary file " + tmp.path() + ")");
  }
  tmp.commit();
}

}  // namespace granlab::output
