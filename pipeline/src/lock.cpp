#include "flow/lock.h"

#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <cerrno>
#include <cstdlib>
#include <csignal>
#include <cstring>
#include <ctime>
#include <filesystem>
#include <sstream>

#include "flow/error.h"

namespace flow {

std::string host_name() {
  char buf[256] = {};
  if (::gethostname(buf, sizeof buf - 1) != 0) return "unknown";
  return buf;
}

namespace {

std::string read_all(int fd) {
  std::string out;
  char buf[512];
  ssize_t n;
  ::lseek(fd, 0, SEEK_SET);
  while ((n = ::read(fd, buf, sizeof buf)) > 0) out.append(buf, static_cast<std::size_t>(n));
  return out;
}

std::string field(const std::string& text, const std::string& name) {
  std::istringstream in(text);
  std::string line;
  while (std::getline(in, line))
    if (line.rfind(name + " ", 0) == 0) return line.substr(name.size() + 1);
  return {};
}

}  // namespace

RunLock::RunLock(const std::string& path) {
  std::error_code ec;
  std::filesystem::create_directories(std::filesystem::path(path).parent_path(), ec);
  fd_ = ::open(path.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
  if (fd_ < 0) throw Error(path + ": cannot open the lock file: " + std::strerror(errno));
  if (::flock(fd_, LOCK_EX | LOCK_NB) != 0) {
    std::string holder = read_all(fd_);
    ::close(fd_);
    fd_ = -1;
    std::string who = field(holder, "pid").empty()
                          ? "another flow runner"
                          : "another flow runner (pid " + field(holder, "pid") + " on host " + field(holder, "host") +
                                ", started " + field(holder, "started") + ")";
    throw Error(who + " is working in this directory (lock " + path +
                "); wait for it to finish or stop it first");
  }
  std::string previous = read_all(fd_);
  if (!field(previous, "pid").empty()) {
    std::string pid = field(previous, "pid"), host = field(previous, "host");
    bool alive = host == host_name() && ::kill(static_cast<pid_t>(std::strtol(pid.c_str(), nullptr, 10)), 0) == 0;
    stale_note_ = "cleared a stale lock left by pid " + pid + " on host " + host +
                  (alive ? " (that pid now belongs to another process)" : " (no longer running)");
  }
  char when[64];
  std::time_t now = std::time(nullptr);
  std::strftime(when, sizeof when, "%Y-%m-%dT%H:%M:%S%z", std::localtime(&now));
  std::string text = "pid " + std::to_string(::getpid()) + "\nhost " + host_name() + "\nstarted " + when + "\n";
  if (::ftruncate(fd_, 0) != 0 || ::pwrite(fd_, text.data(), text.size(), 0) != static_cast<ssize_t>(text.size()))
    throw Error(path + ": cannot write the lock file: " + std::strerror(errno));
}

RunLock::~RunLock() {
  if (fd_ < 0) return;
  // Emptied, not removed: removing would let a runner that opened the old file lock a ghost.
  (void)!::ftruncate(fd_, 0);
  ::close(fd_);
}

}  // namespace flow
