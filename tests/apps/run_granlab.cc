#include "tests/apps/run_granlab.h"

#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <fstream>
#include <sstream>
#include <thread>

extern char** environ;

namespace granlab::cli_test {

namespace {

std::string take(const std::filesystem::path& p) {
  std::ostringstream s;
  s << std::ifstream(p, std::ios::binary).rdbuf();
  std::filesystem::remove(p);
  return s.str();
}

// The child: working folder, /dev/null on stdin, the two files on stdout and stderr, exec.
[[noreturn]] void exec_child(const std::string& binary, const std::vector<std::string>& args,
                             const std::filesystem::path& work_dir, const std::string& out, const std::string& err) {
  const int in = open("/dev/null", O_RDONLY);
  const int o = open(out.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  const int e = open(err.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  if (in < 0 || o < 0 || e < 0 || chdir(work_dir.c_str()) != 0) _exit(127);
  dup2(in, 0);
  dup2(o, 1);
  dup2(e, 2);
  std::vector<char*> argv{const_cast<char*>(binary.c_str())};
  for (const std::string& a : args) argv.push_back(const_cast<char*>(a.c_str()));
  argv.push_back(nullptr);
  execv(binary.c_str(), argv.data());
  _exit(127);
}

}  // namespace

Result run(const std::string& binary, const std::vector<std::string>& args, const std::filesystem::path& work_dir,
        double limit_s) {
  static int count = 0;
  const std::string stem = (std::filesystem::temp_directory_path() /
                            ("granlab_cli_" + std::to_string(getpid()) + "_" + std::to_string(++count)))
                               .string();
  const pid_t pid = fork();
  if (pid == 0) exec_child(binary, args, work_dir, stem + ".out", stem + ".err");
  Result r;
  int status = 0;
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(limit_s);
  while (pid > 0 && waitpid(pid, &status, WNOHANG) == 0) {
    if (std::chrono::steady_clock::now() > deadline) {
      kill(pid, SIGKILL);
      waitpid(pid, &status, 0);
      r.timed_out = true;
      break;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  r.exit_code = pid > 0 && !r.timed_out && WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  r.out = take(stem + ".out");
  r.err = take(stem + ".err");
  return r;
}

std::string command_line(const std::vector<std::string>& args) {
  std::string s = "granlab";
  for (const std::string& a : args) s += " " + a;
  return s;
}

int interrupted_run(const std::string& binary, const std::vector<std::string>& args, int sig, double after_s) {
  std::vector<char*> argv;
  argv.push_back(const_cast<char*>(binary.c_str()));
  for (const auto& a : args) argv.push_back(const_cast<char*>(a.c_str()));
  argv.push_back(nullptr);
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, 1, "/dev/null", O_WRONLY, 0);
  posix_spawn_file_actions_addopen(&actions, 2, "/dev/null", O_WRONLY, 0);
  pid_t pid = 0;
  if (posix_spawn(&pid, binary.c_str(), &actions, nullptr, argv.data(), environ) != 0) return -1;
  posix_spawn_file_actions_destroy(&actions);
  std::this_thread::sleep_for(std::chrono::duration<double>(after_s));
  kill(pid, sig);
  int status = 0;
  waitpid(pid, &status, 0);
  return WIFEXITED(status) ? WEXITSTATUS(status) : -WTERMSIG(status);
}

}  // namespace granlab::cli_test
