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

// A file in /tmp holding the bytes, one per process, rewritten on every input.
inline const std::string& write_input(const uint8_t* data, size_t size, const char* suffix) {
  static const std::string path = "/tmp/granlab-fuzz-" + std::to_string(::getpid()) + suffix;
  write_file(path, data, size);
  return path;
}

}  // namespace granlab::fuzz
