// SHA-256 of a file, for the law file's provenance (OpenSSL's libcrypto).
#pragma once
#include <string>

namespace granlab::calibrate {

// Lower-case hex digest of the bytes of `data`.
std::string sha256_hex(const std::string& data);
// Of the file at `path`; throws InputError when it cannot be read.
std::string sha256_file(const std::string& path);

}  // namespace granlab::calibrate
