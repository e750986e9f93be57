// SHA-256 of bytes and of files, for provenance: the inputs of a law file, the scene and
// overrides of an HDF5 output (OpenSSL's libcrypto).
#pragma once
#include <string>

namespace granlab {

// Lower-case hex digest of the bytes of `data`.
std::string sha256_hex(const std::string& data);
// Of the file at `path`; throws InputError when it cannot be read.
std::string sha256_file(const std::string& path);

}  // namespace granlab
