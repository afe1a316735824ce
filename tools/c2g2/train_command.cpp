// c2g2 train vqvae|ldm|srd|fgd: one training stage from a clip dataset and a
// recipe. Ctrl-C writes a checkpoint; running the same command again resumes.
//
// --nproc-per-node N starts N worker processes of this command (one rank
// each) and waits for them; a worker, or a process started by torchrun or by
// hand, takes its rank from --rank/--world-size/--master-addr/--master-port
// or from RANK, WORLD_SIZE, MASTER_ADDR and MASTER_PORT.
#include <arpa/inet.h>
#include <netinet/in.h>
#include <signal.h>
#include <spawn.h>
#include <sys/socket.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <memory>
#include <string>
#include <thread>
#include <vector>

#include "commands.h"
#include "core/error.h"
#include "core/limits.h"
#include "progress_bar.h"
#include "shared_options.h"
#include "training/train_model.h"

namespace c2g2::cli {
namespace {

struct TrainArgs {
  std::string stage, data, recipe, out, from;
  int threads = 0;
  int64_t stop_after = 0;
  bool restart = false, quiet = false;
  // Data parallel: -1 / empty / 0 where not given (the environment decides).
  int nproc_per_node = 1, nnodes = 1, node_rank = 0;
  int rank = -1, world_size = 0, master_port = 0;
  std::string master_addr;
  double timeout = kDefaultTrainingTimeoutSeconds;
  std::string device = "cpu";
};

constexpr const char* kWorkerVariable = "C2G2_TRAIN_WORKER";  // set by --nproc-per-node in its workers

std::atomic<int> g_interrupted{0};
extern "C" void on_interrupt(int) { g_interrupted.store(1); }

// An integer environment variable within [lo, hi], or `fallback` when unset.
int env_integer(const char* name, int lo, int hi, int fallback) {
  const char* text = std::getenv(name);
  if (!text || !*text) return fallback;
  char* end = nullptr;
  const long value = std::strtol(text, &end, 10);
  if (*end != '\0' || value < lo || value > hi)
    fail(ErrorCode::kInvalidArgument, std::string(name) + "=" + text + " is not an integer in " + std::to_string(lo) +
                                          ".." + std::to_string(hi));
  return static_cast<int>(value);
}

DataParallelOptions parallel_options(const TrainArgs& a) {
  DataParallelOptions o;
  o.world_size = a.world_size > 0 ? a.world_size : env_integer("WORLD_SIZE", 1, kMaxTrainingRanks, 1);
  o.rank = a.rank >= 0 ? a.rank : env_integer("RANK", 0, kMaxTrainingRanks - 1, 0);
  if (o.rank >= o.world_size)
    fail(ErrorCode::kInvalidArgument, "data-parallel training: rank " + std::to_string(o.rank) +
                                          " is outside a world of " + std::to_string(o.world_size));
  const char* addr = std::getenv("MASTER_ADDR");
  o.master_addr = !a.master_addr.empty() ? a.master_addr : addr && *addr ? addr : "127.0.0.1";
  o.master_port = a.master_port > 0 ? a.master_port : env_integer("MASTER_PORT", 1, 65535, 29500);
  o.timeout_seconds = a.timeout;
  o.local_rank = env_integer("LOCAL_RANK", 0, kMaxTrainingRanks - 1, 0);
  o.cuda = a.device == "cuda";
  return o;
}

// A port free on the loopback now, for a one-node run without MASTER_PORT.
int free_loopback_port() {
  const int fd = ::socket(AF_INET, SOCK_STREAM, 0);
  sockaddr_in address{};
  address.sin_family = AF_INET;
  address.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  socklen_t length = sizeof address;
  const bool ok = fd >= 0 && ::bind(fd, reinterpret_cast<sockaddr*>(&address), sizeof address) == 0 &&
                  ::getsockname(fd, reinterpret_cast<sockaddr*>(&address), &length) == 0;
  if (fd >= 0) ::close(fd);
  if (!ok) fail(ErrorCode::kIo, "data-parallel training: no free port on 127.0.0.1 for the rendezvous");
  return ntohs(address.sin_port);
}

std::vector<std::string> own_command_line() {
  std::ifstream in("/proc/self/cmdline", std::ios::binary);
  std::vector<std::string> args;
  std::string arg;
  while (std::getline(in, arg, '\0')) args.push_back(arg);
  if (args.empty()) fail(ErrorCode::kIo, "/proc/self/cmdline: cannot read this command's arguments");
  return args;
}

std::string exit_description(int status) {
  if (WIFSIGNALED(status)) return "was killed by signal " + std::to_string(WTERMSIG(status));
  return "exited with status " + std::to_string(WEXITSTATUS(status));
}

// --nproc-per-node: this command again, once per local rank, with the
// torchrun variables set; waits for every worker. When one fails, the others
// stop by themselves within the timeout (they name it); any still running
// after that is terminated.
void launch_workers(const TrainArgs& a) {
  const int local = a.nproc_per_node;
  const int world = local * a.nnodes;
  if (world > kMaxTrainingRanks)
    fail(ErrorCode::kInvalidArgument, "data-parallel training: " + std::to_string(world) + " ranks, over " +
                                          std::to_string(kMaxTrainingRanks));
  if (a.node_rank >= a.nnodes)
    fail(ErrorCode::kInvalidArgument, "--node-rank " + std::to_string(a.node_rank) + " is outside --nnodes " +
                                          std::to_string(a.nnodes));
  const char* addr_env = std::getenv("MASTER_ADDR");
  const std::string addr = !a.master_addr.empty() ? a.master_addr : addr_env && *addr_env ? addr_env : "127.0.0.1";
  int port = a.master_port > 0 ? a.master_port : env_integer("MASTER_PORT", 1, 65535, 0);
  if (port == 0) port = a.nnodes == 1 ? free_loopback_port() : 29500;
  std::vector<std::string> args = own_command_line();
  if (a.threads == 0) {  // share the cores
    const unsigned cores = std::max(1u, std::thread::hardware_concurrency());
    args.push_back("--threads");
    args.push_back(std::to_string(std::max(1u, cores / static_cast<unsigned>(local))));
  }
  std::vector<char*> argv;
  for (auto& s : args) argv.push_back(s.data());
  argv.push_back(nullptr);

  std::vector<pid_t> pids(local, -1);
  for (int i = 0; i < local; ++i) {
    std::vector<std::string> env;
    for (char** e = environ; *e; ++e) {
      const std::string entry = *e;
      bool ours = false;
      for (const char* name : {"RANK=", "WORLD_SIZE=", "LOCAL_RANK=", "LOCAL_WORLD_SIZE=", "MASTER_ADDR=",
                               "MASTER_PORT=", "C2G2_TRAIN_WORKER="})
        ours = ours || entry.rfind(name, 0) == 0;
      if (!ours) env.push_back(entry);
    }
    const int rank = a.node_rank * local + i;
    env.push_back("RANK=" + std::to_string(rank));
    env.push_back("WORLD_SIZE=" + std::to_string(world));
    env.push_back("LOCAL_RANK=" + std::to_string(i));
    env.push_back("LOCAL_WORLD_SIZE=" + std::to_string(local));
    env.push_back("MASTER_ADDR=" + addr);
    env.push_back("MASTER_PORT=" + std::to_string(port));
    env.push_back(std::string(kWorkerVariable) + "=1");
    std::vector<char*> envp;
    for (auto& s : env) envp.push_back(s.data());
    envp.push_back(nullptr);
    if (posix_spawn(&pids[i], "/proc/self/exe", nullptr, nullptr, argv.data(), envp.data()) != 0) {
      for (int j = 0; j < i; ++j) ::kill(pids[j], SIGTERM);
      fail(ErrorCode::kIo, "data-parallel training: cannot start worker " + std::to_string(i));
    }
  }
  std::signal(SIGINT, on_interrupt);
  using Clock = std::chrono::steady_clock;
  std::string failure;
  Clock::time_point deadline = Clock::time_point::max();
  int running = local;
  bool forwarded = false;
  while (running > 0) {
    if (g_interrupted.load() && !forwarded) {  // the workers checkpoint and stop together
      for (pid_t p : pids)
        if (p > 0) ::kill(p, SIGINT);
      forwarded = true;
    }
    int status = 0;
    const pid_t done = ::waitpid(-1, &status, WNOHANG);
    if (done > 0) {
      for (int i = 0; i < local; ++i)
        if (pids[i] == done) {
          pids[i] = -1;
          --running;
          const bool ok = WIFEXITED(status) && WEXITSTATUS(status) == 0;
          const bool cancelled = forwarded && WIFEXITED(status) && WEXITSTATUS(status) == 130;
          if (cancelled && failure.empty()) failure = "cancelled";
          if (!ok && !cancelled && (failure.empty() || failure == "cancelled")) {
            failure = "rank " + std::to_string(a.node_rank * local + i) + " " + exit_description(status);
            deadline = Clock::now() + std::chrono::milliseconds(static_cast<int64_t>(a.timeout * 1000) + 10000);
          }
        }
      continue;
    }
    if (Clock::now() > deadline) {
      for (pid_t p : pids)
        if (p > 0) ::kill(p, SIGTERM);
      deadline = Clock::time_point::max();
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  }
  std::signal(SIGINT, SIG_DFL);
  if (failure == "cancelled")
    fail(ErrorCode::kCancelled, "data-parallel training: every rank stopped with a checkpoint; run the same command to resume");
  if (!failure.empty()) fail(ErrorCode::kIo, "data-parallel training: " + failure);
}

void run_train(const TrainArgs& a) {
  const char* worker = std::getenv(kWorkerVariable);
  if (a.nproc_per_node > 1 && !(worker && *worker)) return launch_workers(a);
  TrainRequest request;
  request.stage = *find_training_stage(a.stage);
  request.data_dir = a.data;
  request.recipe_path = a.recipe;
  request.out_dir = a.out;
  request.from_pack = a.from;
  request.threads = a.threads;
  request.device = device_option(a.device);
  request.run.resume = !a.restart;
  request.run.stop_after_steps = a.stop_after;
  request.run.cancel = &g_interrupted;
  request.parallel = parallel_options(a);
  const bool lead = request.parallel.rank == 0;  // the other ranks train silently
  ProgressBar bar("training " + a.stage, !a.quiet && lead);
  request.run.progress = [&bar](const TrainingProgress& p) {
    char note[64];
    std::snprintf(note, sizeof note, "loss %.5f", p.loss);
    bar.update(p.step, p.total_steps, note);
  };
  std::signal(SIGINT, on_interrupt);
  const TrainOutcome outcome = train_stage(request);
  std::signal(SIGINT, SIG_DFL);
  bar.finish();
  if (a.quiet || !lead) return;
  const TrainingRunReport& r = outcome.run;
  if (r.resumed) std::fprintf(stderr, "c2g2: resumed from step %lld\n", static_cast<long long>(r.resumed_from_step));
  if (request.parallel.world_size > 1 && r.steps_done > r.resumed_from_step) {
    const double steps = static_cast<double>(r.steps_done - r.resumed_from_step);
    std::fprintf(stderr, "c2g2: %d ranks, %.2f steps/s, %.1f ms a step in communication\n",
                 request.parallel.world_size, steps / r.seconds, 1000.0 * r.communication_seconds / steps);
  }
  if (!outcome.result_written) {
    std::fprintf(stderr, "c2g2: stopped at step %lld of %lld; run the same command to resume\n",
                 static_cast<long long>(r.steps_done), static_cast<long long>(r.total_steps));
    return;
  }
  std::fprintf(stderr, "c2g2: trained %s for %lld steps in %.1f s: loss %.5f", a.stage.c_str(),
               static_cast<long long>(r.total_steps), r.seconds, r.final_loss);
  if (r.validation_loss >= 0.0) std::fprintf(stderr, ", validation %.5f", r.validation_loss);
  std::fprintf(stderr, "; wrote %s (log in %s)\n", a.out.c_str(), outcome.work_dir.c_str());

}

}  // namespace

void add_train_command(CLI::App& app) {
  auto* cmd = app.add_subcommand("train", "Train one C2G2 stage (vqvae, ldm, srd) or the FGD network (fgd)");
  auto a = std::make_shared<TrainArgs>();
  cmd->add_option("stage", a->stage, "vqvae, ldm, srd or fgd")->required()->check(
      CLI::IsMember({"vqvae", "ldm", "srd", "fgd"}));
  cmd->add_option("--data", a->data, "Clip dataset directory (dataset.json + shards)")->required();
  cmd->add_option("--recipe", a->recipe, "Training recipe (.json; see recipes/)")->required();
  cmd->add_option("--out", a->out, "Output directory: the model pack (or FGD network) and training/")->required();
  cmd->add_option("--from", a->from, "ldm, srd: the pack with the trained VQ-VAE to start from");
  cmd->add_option("--threads", a->threads, "Compute threads (default: all cores)")->check(CLI::Range(1, 1024));
  cmd->add_option("--stop-after", a->stop_after, "Stop with a checkpoint after this many steps (resume later)")
      ->check(CLI::Range(int64_t(1), int64_t(1) << 40));
  cmd->add_option("--device", a->device, "cpu (default) or cuda: where the modules and batches live (cuda is untested)")
      ->check(CLI::IsMember({"cpu", "cuda"}));
  cmd->add_flag("--restart", a->restart, "Ignore an existing checkpoint and start from step 0");
  cmd->add_option("--nproc-per-node", a->nproc_per_node, "Data parallel: start this many worker processes (ranks) here")
      ->check(CLI::Range(1, kMaxTrainingProcessesPerNode));
  cmd->add_option("--nnodes", a->nnodes, "Data parallel: machines taking part, each running --nproc-per-node ranks")
      ->check(CLI::Range(1, kMaxTrainingRanks));
  cmd->add_option("--node-rank", a->node_rank, "Data parallel: this machine's index among --nnodes (0 hosts rank 0)")
      ->check(CLI::Range(0, kMaxTrainingRanks - 1));
  cmd->add_option("--rank", a->rank, "Data parallel: this process's rank (default: RANK, else 0)")
      ->check(CLI::Range(0, kMaxTrainingRanks - 1));
  cmd->add_option("--world-size", a->world_size, "Data parallel: ranks in all (default: WORLD_SIZE, else 1)")
      ->check(CLI::Range(1, kMaxTrainingRanks));
  cmd->add_option("--master-addr", a->master_addr, "Data parallel: rank 0's address (default: MASTER_ADDR, else 127.0.0.1)");
  cmd->add_option("--master-port", a->master_port, "Data parallel: rank 0's rendezvous port (default: MASTER_PORT, else 29500; "
                                                   "a free one for --nproc-per-node on one machine)")
      ->check(CLI::Range(1, 65535));
  cmd->add_option("--timeout", a->timeout, "Data parallel: seconds to wait for the other ranks before stopping")
      ->check(CLI::Range(kMinTrainingTimeoutSeconds, kMaxTrainingTimeoutSeconds));
  cmd->add_flag("-q,--quiet", a->quiet, "No progress bar or summary");
  cmd->callback([a] { run_train(*a); });
}

}  // namespace c2g2::cli
