#pragma once
// `spectra serve`, the real binary, as a child process on a free loopback port: for the tests
// that kill it (SIGKILL mid-point), limit it (RLIMIT_FSIZE) or read its memory (VmRSS), which
// an in-process server cannot stand in for.
#include <fcntl.h>
#include <signal.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <fstream>
#include <regex>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

namespace spectra::service::test {

class ServeProcess {
 public:
  // Starts `spectra serve --results results_dir` with `extra` flags, logging to log_path.
  // `max_file_bytes` (RLIMIT_FSIZE) is set in the child before exec, as `ulimit -f` would.
  ServeProcess(const std::string& results_dir, const std::string& log_path, const std::vector<std::string>& extra = {},
               rlim_t max_file_bytes = RLIM_INFINITY)
      : log_path_(log_path) {
    std::vector<std::string> args = {SPECTRA_CLI, "serve", "--listen", "127.0.0.1:0", "--results", results_dir, "-t", "2"};
    args.insert(args.end(), extra.begin(), extra.end());
    std::vector<char*> argv;
    for (std::string& a : args) argv.push_back(a.data());
    argv.push_back(nullptr);
    const int log = ::open(log_path.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    const rlimit limit{max_file_bytes, max_file_bytes};
    pid_ = fork();
    if (pid_ == 0) {  // only async-signal-safe calls from here: the test process has threads
      dup2(log, 1);
      dup2(log, 2);
      if (max_file_bytes != RLIM_INFINITY) setrlimit(RLIMIT_FSIZE, &limit);
      execv(argv[0], argv.data());
      _exit(127);
    }
    ::close(log);
    const std::regex port_re("\\(port ([0-9]+)\\)");
    for (int i = 0; i < 600 && address_.empty() && alive(); ++i) {
      std::smatch m;
      const std::string text = log_text();
      if (std::regex_search(text, m, port_re)) address_ = "127.0.0.1:" + m[1].str();
      else std::this_thread::sleep_for(std::chrono::milliseconds(25));
    }
  }
  ~ServeProcess() {
    if (pid_ > 0 && alive()) stop(SIGTERM);
  }
  ServeProcess(const ServeProcess&) = delete;
  ServeProcess& operator=(const ServeProcess&) = delete;

  const std::string& address() const { return address_; }  // empty when it did not start
  pid_t pid() const { return pid_; }
  std::string log_text() const {
    std::ifstream in(log_path_);
    std::stringstream ss;
    ss << in.rdbuf();
    return ss.str();
  }
  bool alive() {
    if (exited_) return false;
    int status = 0;
    if (waitpid(pid_, &status, WNOHANG) == pid_) exited_ = true, status_ = status;
    return !exited_;
  }
  // Sends `sig` and waits for the exit; returns the wait status.
  int stop(int sig) {
    if (alive()) {
      kill(pid_, sig);
      waitpid(pid_, &status_, 0);
      exited_ = true;
    }
    return status_;
  }
  int wait_status() const { return status_; }
  // A memory figure of /proc/<pid>/status in bytes ("VmRSS", "RssAnon", "RssFile": kB there);
  // 0 when unreadable.
  uint64_t status_bytes(const std::string& field) const {
    std::ifstream in("/proc/" + std::to_string(pid_) + "/status");
    std::string line;
    while (std::getline(in, line))
      if (line.rfind(field + ":", 0) == 0) return std::stoull(line.substr(field.size() + 1)) * 1024;
    return 0;
  }

 private:
  std::string log_path_, address_;
  pid_t pid_ = -1;
  bool exited_ = false;
  int status_ = 0;
};

}  // namespace spectra::service::test
