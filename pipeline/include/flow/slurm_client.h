#pragma once
// The SLURM commands the executor needs, behind an interface so that its bookkeeping can be
// tested without a cluster. SlurmCli runs the real client programs.
#include <chrono>
#include <optional>
#include <string>
#include <vector>

#include "flow/slurm_status.h"

namespace flow {

struct SubmitResult {
  std::string job_id;  // empty on failure
  std::string error;
};

class SlurmClient {
 public:
  virtual ~SlurmClient() = default;
  // sbatch --parsable <options> <script>
  virtual SubmitResult submit(const std::vector<std::string>& options, const std::string& script) = 0;
  // The jobs (all tasks of array jobs) SLURM still lists; nullopt when the query failed.
  virtual std::optional<std::vector<SlurmJobState>> queue(const std::vector<std::string>& job_ids) = 0;
  // The accounting records; nullopt when the query failed or accounting is not kept.
  virtual std::optional<std::vector<SlurmJobState>> accounting(const std::vector<std::string>& job_ids) = 0;
  // Returns an error message, or "".
  virtual std::string cancel(const std::vector<std::string>& job_ids) = 0;
};

class SlurmCli final : public SlurmClient {
 public:
  explicit SlurmCli(std::chrono::milliseconds deadline = std::chrono::seconds(60)) : deadline_(deadline) {}
  SubmitResult submit(const std::vector<std::string>& options, const std::string& script) override;
  std::optional<std::vector<SlurmJobState>> queue(const std::vector<std::string>& job_ids) override;
  std::optional<std::vector<SlurmJobState>> accounting(const std::vector<std::string>& job_ids) override;
  std::string cancel(const std::vector<std::string>& job_ids) override;

 private:
  std::chrono::milliseconds deadline_;
  bool accounting_off_ = false;  // sacct said so once; not asked again
};

}  // namespace flow
