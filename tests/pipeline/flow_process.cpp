#include "flow_process.h"

#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <thread>

namespace flow::testing {

namespace fs = std::filesystem;

Sandbox::Sandbox() {
  static int counter = 0;
  dir_ = fs::temp_directory_path() / ("flow_e2e_" + std::to_string(::getpid()) + "_" + std::to_string(counter++));
  fs::remove_all(dir_);
  fs::create_directories(dir_);
}

Sandbox::~Sandbox() {
  std::error_code ec;
  fs::remove_all(dir_, ec);
}

void Sandbox::write(const std::string& rel, const std::string& content, bool executable) const {
  fs::path p = dir_ / rel;
  fs::create_directories(p.parent_path());
  std::ofstream(p, std::ios::binary | std::ios::trunc) << content;
  if (executable) fs::permissions(p, fs::perms::owner_exec, fs::perm_options::add);
}

std::string Sandbox::read(const std::string& rel) const {
  std::ifstream in(dir_ / rel, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

bool Sandbox::exists(const std::string& rel) const { return fs::exists(dir_ / rel); }

FlowRun Sandbox::flow(const std::string& args) const {
  std::string command = "cd '" + dir_.string() + "' && " FLOW_EXE " " + args + " > .flow_out 2> .flow_err";
  int status = std::system(command.c_str());
  FlowRun r;
  r.rc = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  r.out = read(".flow_out");
  r.err = read(".flow_err");
  return r;
}

pid_t Sandbox::spawn(const std::string& args, const std::string& tag) const {
  std::string command = "exec " FLOW_EXE " " + args + " > ." + tag + "_out 2> ." + tag + "_err";
  pid_t pid = ::fork();
  if (pid == 0) {
    if (::chdir(dir_.c_str()) != 0) ::_exit(127);
    ::execl("/bin/sh", "sh", "-c", command.c_str(), static_cast<char*>(nullptr));
    ::_exit(127);
  }
  if (pid < 0) throw std::runtime_error("fork failed");
  return pid;
}

bool Sandbox::wait_for(const std::string& rel, double seconds) const {
  auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(seconds);
  while (std::chrono::steady_clock::now() < deadline) {
    if (exists(rel)) return true;
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  return exists(rel);
}

nlohmann::json Sandbox::provenance() const {
  FlowRun r = flow("--provenance");
  if (r.rc != 0) throw std::runtime_error("flow --provenance failed: " + r.err);
  return nlohmann::json::parse(r.out);
}

std::set<std::string> Sandbox::ran_in_last_run() const {
  nlohmann::json p = provenance();
  std::set<std::string> keys;
  for (const auto& rec : p["records"])
    if (rec["run"] == p["last_run"]) keys.insert(rec["key"].get<std::string>());
  return keys;
}

}  // namespace flow::testing
