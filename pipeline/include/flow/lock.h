#pragma once
// One runner per working directory. The lock is a flock() on .flow/lock, so the kernel releases it
// when the holder dies in any way: a stale lock never needs `--unlock`. The file also names the
// holder (pid, host, start) for the message a second runner prints.
#include <string>

namespace flow {

class RunLock {
 public:
  // Throws flow::Error naming the holder if another runner has the lock.
  explicit RunLock(const std::string& path);
  ~RunLock();
  RunLock(const RunLock&) = delete;
  RunLock& operator=(const RunLock&) = delete;
  // Non-empty if a previous holder died without releasing: what it was.
  const std::string& stale_note() const { return stale_note_; }

 private:
  int fd_ = -1;
  std::string stale_note_;
};

std::string host_name();

}  // namespace flow
