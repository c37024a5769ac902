// flow: run a Snakefile-like workflow incrementally. See pipeline/README.md.
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <iostream>
#include <memory>
#include <thread>

#include <CLI/CLI.hpp>

#include "flow/build.h"
#include "flow/disk.h"
#include "flow/graph.h"
#include "flow/inspect.h"
#include "flow/journal.h"
#include "flow/local_executor.h"
#include "flow/lock.h"
#include "flow/plan.h"
#include "flow/progress.h"
#include "flow/slurm_executor.h"
#include "flow/workflow.h"

namespace {

struct Args {
  std::vector<std::string> targets;
  std::string workflow = "Flowfile";
  std::string directory;
  bool dry_run = false, keep_going = false, force_all = false, summary = false, dag = false, provenance = false,
       keep_temp = false, quiet = false, timings = false;
  int cores = 1;
  flow::ConfigOptions config;
  std::vector<std::string> force_rules, until_rules, resources;
  std::string executor = "local";
  std::string slurm_config, slurm_partition, slurm_account;
  std::vector<std::string> slurm_flags;
  double slurm_poll_s = 0;
  std::size_t slurm_array_min = 0;
};

// With SLURM, -j bounds the cores that submitted jobs request together, not this machine's.
constexpr int kSlurmDefaultCores = 512;

flow::SlurmOptions slurm_options(const Args& a) {
  flow::SlurmOptions o = a.slurm_config.empty() ? flow::SlurmOptions{} : flow::load_slurm_options(a.slurm_config);
  flow::SlurmRuleOptions given;
  if (!a.slurm_partition.empty()) given.partition = a.slurm_partition;
  if (!a.slurm_account.empty()) given.account = a.slurm_account;
  given.flags = a.slurm_flags;
  o.defaults = o.defaults.overlaid(given);
  if (a.slurm_poll_s > 0) o.poll_s = a.slurm_poll_s;
  if (a.slurm_array_min > 0) o.array_min = a.slurm_array_min;
  return o;
}

// A large workflow's graph is freed by the OS when flow exits: freeing ten thousand jobs piece by
// piece costs a sizeable part of a no-op run. The objects stay reachable, so leak checkers agree.
template <class T, class... Args>
T& kept_until_exit(Args&&... args) {
  static auto* kept = new std::vector<std::shared_ptr<void>>();
  auto object = std::make_shared<T>(std::forward<Args>(args)...);
  kept->push_back(object);
  return *object;
}

double seconds_since(std::chrono::steady_clock::time_point t) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t).count();
}

std::map<std::string, long long> parse_resources(const std::vector<std::string>& items) {
  std::map<std::string, long long> out;
  for (const auto& item : items) {
    auto eq = item.find('=');
    try {
      if (eq == std::string::npos || eq == 0) throw std::invalid_argument("no =");
      std::size_t used = 0;
      long long v = std::stoll(item.substr(eq + 1), &used);
      if (used != item.size() - eq - 1) throw std::invalid_argument("trailing text");
      out[item.substr(0, eq)] = v;
    } catch (const std::exception&) {
      throw flow::Error("--resources " + item + ": expected NAME=INTEGER, e.g. mem_mb=16000");
    }
  }
  return out;
}

int run(const Args& a) {
  using clock = std::chrono::steady_clock;
  const std::string state_dir = ".flow";
  const std::string journal_path = state_dir + "/journal";
  if (a.provenance) {
    flow::Journal& journal = kept_until_exit<flow::Journal>(journal_path);
    std::cout << flow::provenance_report(journal, a.targets).dump(2) << "\n";
    return 0;
  }
  auto t0 = clock::now();
  flow::RealDisk disk;
  auto& wf = kept_until_exit<flow::Workflow>(flow::load_workflow(disk, a.workflow, a.config));
  auto& graph = kept_until_exit<flow::Graph>(flow::build_graph(wf, flow::GraphOptions{a.targets}, disk));
  double t_graph = seconds_since(t0);

  bool read_only = a.dry_run || a.summary || a.dag;
  std::unique_ptr<flow::RunLock> lock;
  if (!read_only) {
    lock = std::make_unique<flow::RunLock>(state_dir + "/lock");
    if (!lock->stale_note().empty() && !a.quiet) std::cerr << "flow: " << lock->stale_note() << "\n";
  }
  auto t1 = clock::now();
  auto& journal = kept_until_exit<flow::Journal>(journal_path);
  for (const auto& w : journal.warnings()) std::cerr << "flow: warning: " << w << "\n";
  if (!read_only) journal.open_for_append();
  auto& hashes = kept_until_exit<flow::FileHashes>(graph, journal, disk);
  flow::PlanOptions plan_options{a.force_all, {a.force_rules.begin(), a.force_rules.end()},
                                 {a.until_rules.begin(), a.until_rules.end()}};
  auto& plan = kept_until_exit<flow::Plan>(flow::make_plan(graph, wf, journal, hashes, plan_options));
  double t_plan = seconds_since(t1);
  if (a.timings)
    std::cerr << "flow: timings: graph " << t_graph << " s (" << graph.jobs.size() << " jobs), journal+plan " << t_plan
              << " s\n";

  if (a.dry_run) flow::print_dry_run(std::cout, wf, graph, plan);
  if (a.summary) flow::print_summary(std::cout, wf, graph, plan, journal, hashes);
  if (a.dag) flow::print_dot(std::cout, wf, graph, plan);
  if (read_only) return 0;
  if (plan.scheduled.empty()) {
    if (!a.quiet) std::cerr << "flow: nothing to be done (" << graph.jobs.size() << " jobs up to date)\n";
    journal.compact_if_needed();
    return 0;
  }

  flow::BuildOptions options;
  options.cores = a.cores;
  options.keep_going = a.keep_going;
  options.keep_temp = a.keep_temp;
  options.resources = parse_resources(a.resources);
  options.state_dir = state_dir;
  options.plan = plan_options;
  bool terminal = ::isatty(STDERR_FILENO) != 0;
  flow::Progress progress(stderr, terminal, plan.scheduled.size(), a.quiet);
  if (!a.quiet)
    progress.message("flow: " + std::to_string(plan.scheduled.size()) + " of " + std::to_string(graph.jobs.size()) +
                     " jobs to run " + (a.executor == "slurm" ? "through SLURM, requesting at most " : "on ") +
                     std::to_string(a.cores) + " core(s)" + (a.executor == "slurm" ? " at once" : ""));
  auto t2 = clock::now();
  flow::BuildResult result;
  {
    flow::SlurmCli slurm_cli;
    std::unique_ptr<flow::Executor> executor;
    if (a.executor == "slurm")
      executor = std::make_unique<flow::SlurmExecutor>(slurm_options(a), slurm_cli, state_dir,
                                                       [&](const std::string& m) {
                                                         if (!a.quiet) progress.message(m);
                                                       });
    else executor = std::make_unique<flow::LocalExecutor>();
    result = flow::run_build(wf, graph, plan, journal, hashes, disk, *executor, progress, options);
  }
  journal.compact_if_needed();
  std::string summary = "flow: " + std::to_string(result.ran) + " ran, " + std::to_string(result.cut_off) +
                        " skipped (inputs unchanged), " + std::to_string(result.failed) + " failed, " +
                        std::to_string(result.not_run) + " not run, in " + flow::format_duration(seconds_since(t2));
  if (!a.quiet || !result.ok()) std::cerr << summary << "\n";
  if (result.interrupted) return 130;
  return result.ok() ? 0 : 1;
}

}  // namespace

int main(int argc, char** argv) {
  Args a;
  CLI::App app{"flow: run a Snakefile-like workflow, rerunning exactly the jobs whose command, params,\n"
               "input content or programs changed. Targets are files or rule names (default: the first rule)."};
  app.add_option("targets", a.targets, "Files or rules to bring up to date (with --provenance: outputs to report)");
  app.add_option("-s,--snakefile,--workflow", a.workflow, "Workflow file")->capture_default_str();
  app.add_option("-d,--directory", a.directory, "Working directory (paths and .flow/ state are relative to it)");
  app.add_flag("-n,--dry-run", a.dry_run, "List the jobs that would run, each with its reason (old -> new)");
  app.add_option("-j,--cores", a.cores, "Cores to use; a job takes its rule's threads (0: all cores)")
      ->capture_default_str();
  app.add_flag("-k,--keep-going", a.keep_going, "After a failure, go on with the jobs that do not depend on it");
  app.add_option("--config", a.config.overrides, "Config overrides KEY.SUB=VALUE (VALUE parsed as JSON if it can be)")
      ->expected(1, -1);
  app.add_option("--configfile", a.config.configfiles, "JSON files merged over the workflow's configfile")
      ->expected(1, -1);
  app.add_option("-R,--forcerun", a.force_rules, "Rerun every job of these rules (and what depends on them)")
      ->expected(1, -1);
  app.add_flag("-F,--forceall", a.force_all, "Rerun every job");
  app.add_option("-U,--until", a.until_rules, "Run only these rules' jobs and what they depend on")->expected(1, -1);
  app.add_option("--resources", a.resources, "Global limits NAME=INTEGER against the rules' resources")
      ->expected(1, -1);
  app.add_flag("--summary", a.summary, "List every output with its state and when it was made");
  app.add_flag("--dag", a.dag, "Print the job graph in Graphviz DOT");
  app.add_flag("--provenance", a.provenance, "Print the provenance records (JSON) of the targets, or of all outputs");
  app.add_flag("--notemp", a.keep_temp, "Keep temp() outputs");
  app.add_flag("-q,--quiet", a.quiet, "Print only errors");
  app.add_flag("--timings", a.timings, "Print how long graph building and planning took");
  app.add_option("--executor", a.executor, "Where jobs run: local, or slurm (sbatch; the nodes must share this directory)")
      ->check(CLI::IsMember({"local", "slurm"}))
      ->capture_default_str();
  app.add_option("--slurm-config", a.slurm_config, "JSON file of SLURM settings, globally and per rule (pipeline/README.md)");
  app.add_option("--slurm-partition", a.slurm_partition, "sbatch --partition for every job (wins over --slurm-config)");
  app.add_option("--slurm-account", a.slurm_account, "sbatch --account for every job (wins over --slurm-config)");
  app.add_option("--slurm-flag", a.slurm_flags, "Extra sbatch option for every job, e.g. --slurm-flag=--qos=normal");
  app.add_option("--slurm-poll", a.slurm_poll_s, "Seconds between squeue calls (default 5)");
  app.add_option("--slurm-array-min", a.slurm_array_min, "Submit at least this many like jobs of a rule as one array (default 8)");
  app.set_version_flag("--version", std::string(FLOW_VERSION_TEXT));
  CLI11_PARSE(app, argc, argv);
  if (a.executor == "slurm" && app.count("--cores") == 0) a.cores = kSlurmDefaultCores;
  if (a.cores <= 0) a.cores = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  try {
    if (!a.directory.empty() && ::chdir(a.directory.c_str()) != 0)
      throw flow::Error(a.directory + ": cannot change into the working directory");
    return run(a);
  } catch (const flow::Error& e) {
    std::cerr << "flow: error: " << e.what() << "\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "flow: internal error: " << e.what() << "\n";
    return 2;
  }
}
