// What every harness shares: the fuzzed bytes as a file (the parsers read paths), and the
// rule that bad input may only ever end in InputError.
#pragma once
#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <string>

namespace granlab::fuzz {

// Writes the bytes to `path`, replacing what was there.
inline void write_file(const std::string& path, const uint8_t* data, size_t size) {
  std::FILE* f = std::fopen(path.c_str(), "wb");
  if (f) {
    if (size) std::fwrite(data, 1, size, f);
    std::fclose(f);
  }
}

// Where the input files go: /dev/shm (memory) when there is one. Rewriting a file on a disk
// file system on every input makes the run wait on the disk (truncation frees and discards
// blocks each time): most of the wall time of a run, at a few hundred executions a second.
inline const std::string& scratch_dir() {
  static const std::string dir = ::access("/dev/shm", W_OK) == 0 ? "/dev/shm" : "/tmp";
  return dir;
}

// A file holding the bytes, one per process, rewritten on every input.
inline const std::string& write_input(const uint8_t* data, size_t size, const char* suffix) {
  static const std::string path = scratch_dir() + "/granlab-fuzz-" + std::to_string(::getpid()) + suffix;
  write_file(path, data, size);
  return path;
}

}  // namespace granlab::fuzz
