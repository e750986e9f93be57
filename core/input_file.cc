#include "core/input_file.h"

#include <filesystem>

#include "core/errors.h"

namespace granlab::input {

std::ifstream open_input(const std::string& path, const std::string& what, std::ios::openmode mode) {
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec))
    throw InputError(path + ": is a directory; a " + what + " file is needed");
  std::ifstream in(path, mode);
  if (!in) throw InputError(path + ": cannot open the " + what + " file (missing or unreadable)");
  return in;
}

}  // namespace granlab::input
