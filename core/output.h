// Outputs: checked before any work starts, and written through a temporary file that is
// renamed over the target only when it is complete (docs/cli.md, "Outputs").
//
// A check refuses (InputError, exit 2), naming the option, the path and why:
//   - a file output whose folder is missing, not a folder or not writable;
//   - a file output that is an existing directory, or a directory output that is a file;
//   - an output that is one of the command's inputs (the same file, however it is spelt).
#pragma once
#include <string>
#include <vector>

namespace granlab::output {

void check_file(const std::string& option, const std::string& path, const std::vector<std::string>& inputs = {});
// A directory output may not exist yet: its nearest existing ancestor must be a writable
// directory. It is not created here (a refused run leaves nothing behind).
void check_dir(const std::string& option, const std::string& path, const std::vector<std::string>& inputs = {});

// True when a and b name the same existing file (or the same normalised absolute path).
bool same_file(const std::string& a, const std::string& b);

// A temporary sibling of `target` (target.tmp.PID, then target.tmp.PID.N for the N-th after
// the first: unique within the process, whichever thread makes it). Registered so that an interrupting
// signal removes it; removed by the destructor unless commit() renamed it over the target.
class TempFile {
 public:
  explicit TempFile(std::string target);
  ~TempFile();
  TempFile(const TempFile&) = delete;
  TempFile& operator=(const TempFile&) = delete;
  const std::string& path() const { return tmp_; }
  const std::string& target() const { return target_; }
  // Renames the temporary over the target; throws std::runtime_error naming both on failure.
  void commit();

 private:
  std::string target_, tmp_;
  bool committed_ = false;
};

// Writes text whole or not at all: through a TempFile renamed over the target.
void write_text(const std::string& path, const std::string& text);

}  // namespace granlab::output
