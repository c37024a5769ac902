#include "flow/local_executor.h"

#include <fcntl.h>
#include <sys/prctl.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <string>

#include "flow/error.h"

extern char** environ;

namespace flow {

namespace {

struct Report {
  int exit_status;
  long peak_rss_kb;
};

constexpr int kGraceSeconds = 5;

int encode(int status) {
  if (WIFEXITED(status)) return WEXITSTATUS(status);
  if (WIFSIGNALED(status)) return 128 + WTERMSIG(status);
  return 255;
}

// Runs in the forked supervisor: only async-signal-safe calls from here on.
[[noreturn]] void supervise(const char* const* argv, char* const* envp, int log_fd, int report_fd, pid_t runner,
                            const sigset_t& mask) {
  ::setpgid(0, 0);
  ::prctl(PR_SET_PDEATHSIG, SIGHUP);
  if (::getppid() != runner) ::_exit(137);  // the runner died before prctl took effect
  int null_fd = ::open("/dev/null", O_RDONLY);
  ::dup2(null_fd, 0);
  ::dup2(log_fd, 1);
  ::dup2(log_fd, 2);
  ::dup2(report_fd, 3);
  ::close_range(4, ~0U, 0);  // the journal and the lock stay with the runner
  pid_t cmd = ::fork();
  if (cmd == 0) {
    ::close(3);
    ::setpgid(0, 0);
    ::signal(SIGPIPE, SIG_DFL);
    sigset_t none;
    sigemptyset(&none);
    ::sigprocmask(SIG_SETMASK, &none, nullptr);
    ::execve("/bin/bash", const_cast<char* const*>(argv), envp);
    static const char msg[] = "flow: cannot execute /bin/bash\n";
    (void)!::write(2, msg, sizeof msg - 1);
    ::_exit(127);
  }
  if (cmd < 0) ::_exit(126);
  ::setpgid(cmd, cmd);
  bool stopping = false;
  for (;;) {
    siginfo_t info;
    int sig;
    if (stopping) {
      timespec grace{kGraceSeconds, 0};
      sig = ::sigtimedwait(&mask, &info, &grace);
      if (sig < 0 && errno == EAGAIN) ::kill(-cmd, SIGKILL);
    } else {
      sig = ::sigwaitinfo(&mask, &info);
    }
    if (sig == SIGHUP) {
      ::kill(-cmd, SIGKILL);  // the runner is gone: nobody would record this job's result
      ::_exit(137);
    }
    if ((sig == SIGINT || sig == SIGTERM) && !stopping) {
      ::kill(-cmd, SIGTERM);
      stopping = true;
    }
    int status = 0;
    struct rusage usage {};
    if (::wait4(cmd, &status, WNOHANG, &usage) == cmd) {
      ::kill(-cmd, SIGKILL);  // background processes the command left behind
      Report report{encode(status), usage.ru_maxrss};
      (void)!::write(3, &report, sizeof report);
      ::_exit(report.exit_status);
    }
  }
}

}  // namespace

LocalExecutor::LocalExecutor() {
  sigemptyset(&mask_);
  for (int s : {SIGCHLD, SIGINT, SIGTERM, SIGHUP}) sigaddset(&mask_, s);
  ::sigprocmask(SIG_BLOCK, &mask_, &old_mask_);
}

LocalExecutor::~LocalExecutor() {
  if (!running_.empty()) {
    cancel_all();
    while (!running_.empty()) wait(std::chrono::milliseconds(200));
  }
  ::sigprocmask(SIG_SETMASK, &old_mask_, nullptr);
}

void LocalExecutor::start(const ExecJob& job) {
  int log_fd = ::open(job.log_path.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (log_fd < 0) throw Error(job.log_path + ": cannot open the job's log: " + std::strerror(errno));
  int report[2];
  if (::pipe2(report, O_CLOEXEC) != 0) {
    ::close(log_fd);
    throw Error(std::string("cannot create a pipe: ") + std::strerror(errno));
  }
  // Everything the children need is prepared before fork().
  std::string threads = "OMP_NUM_THREADS=" + std::to_string(job.threads);
  std::vector<char*> env;
  for (char** e = environ; *e; ++e)
    if (std::strncmp(*e, "OMP_NUM_THREADS=", 16) != 0) env.push_back(*e);
  env.push_back(threads.data());
  env.push_back(nullptr);
  const char* argv[] = {"bash", "-euo", "pipefail", "-c", job.command.c_str(), nullptr};
  pid_t runner = ::getpid();
  pid_t pid = ::fork();
  if (pid == 0) supervise(argv, env.data(), log_fd, report[1], runner, mask_);
  ::close(log_fd);
  ::close(report[1]);
  if (pid < 0) {
    ::close(report[0]);
    throw Error(std::string("cannot fork: ") + std::strerror(errno));
  }
  running_[pid] = Running{job.id, report[0], std::chrono::steady_clock::now()};
}

void LocalExecutor::reap(std::vector<ExecResult>& done) {
  for (auto it = running_.begin(); it != running_.end();) {
    int status = 0;
    // Only our own supervisors: never wait(-1), which would steal children of popen() and friends.
    if (::waitpid(it->first, &status, WNOHANG) != it->first) {
      ++it;
      continue;
    }
    ExecResult r;
    r.id = it->second.id;
    r.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - it->second.start).count();
    Report report{};
    if (::read(it->second.report_fd, &report, sizeof report) == static_cast<ssize_t>(sizeof report)) {
      r.exit_status = report.exit_status;
      r.peak_rss_kb = report.peak_rss_kb;
    } else {
      r.exit_status = encode(status) == 0 ? 255 : encode(status);
    }
    ::close(it->second.report_fd);
    done.push_back(r);
    it = running_.erase(it);
  }
}

std::vector<ExecResult> LocalExecutor::wait(std::chrono::milliseconds timeout) {
  std::vector<ExecResult> done;
  reap(done);
  if (!done.empty()) return done;
  timespec ts{static_cast<time_t>(timeout.count() / 1000), static_cast<long>(timeout.count() % 1000) * 1000000L};
  siginfo_t info;
  int sig = ::sigtimedwait(&mask_, &info, &ts);
  if (sig == SIGINT || sig == SIGTERM || sig == SIGHUP) interrupted_ = true;
  reap(done);
  return done;
}

void LocalExecutor::cancel_all() {
  for (const auto& [pid, job] : running_) ::kill(pid, SIGTERM);
}

}  // namespace flow
