#include "training/data_parallel.h"

#include <torch/csrc/distributed/c10d/ProcessGroupGloo.hpp>
#include <torch/csrc/distributed/c10d/TCPStore.hpp>
#ifdef C2G2_HAVE_NCCL
#include <torch/csrc/distributed/c10d/ProcessGroupNCCL.hpp>
#endif

#include <chrono>
#include <cstdlib>
#include <cstring>

#include "core/error.h"
#include "core/limits.h"

namespace c2g2 {
namespace {

constexpr int64_t kBucketBytes = int64_t(16) << 20;  // large enough for few round trips, small for memory
constexpr auto kHeartbeatPeriod = std::chrono::milliseconds(500);

std::chrono::milliseconds milliseconds(double seconds) {
  return std::chrono::milliseconds(static_cast<int64_t>(seconds * 1000.0));
}

std::string where(const DataParallelOptions& o) { return o.master_addr + ":" + std::to_string(o.master_port); }

std::string rank_key(const char* kind, int rank) { return std::string("c2g2/") + kind + "/" + std::to_string(rank); }

std::string text_of(const std::vector<uint8_t>& bytes) { return std::string(bytes.begin(), bytes.end()); }

bool is_loopback(const std::string& address) {
  return address == "localhost" || address.rfind("127.", 0) == 0 || address == "::1";
}

c10::intrusive_ptr<c10d::ProcessGroup> gloo_group(const c10::intrusive_ptr<c10d::Store>& store,
                                                  const DataParallelOptions& o, std::chrono::milliseconds timeout) {
  auto gloo = c10d::ProcessGroupGloo::Options::create(timeout);
  const char* interface = std::getenv("GLOO_SOCKET_IFNAME");
  if (interface && *interface)
    gloo->devices.push_back(c10d::ProcessGroupGloo::createDeviceForInterface(interface));
  else if (is_loopback(o.master_addr))
    gloo->devices.push_back(c10d::ProcessGroupGloo::createDeviceForHostname("127.0.0.1"));
  else
    gloo->devices.push_back(c10d::ProcessGroupGloo::createDefaultDevice());
  return c10::make_intrusive<c10d::ProcessGroupGloo>(store, o.rank, o.world_size, gloo);
}

}  // namespace

DataParallelGroup::DataParallelGroup(const DataParallelOptions& o) : options_(o) {
  if (o.world_size < 1 || o.world_size > kMaxTrainingRanks)
    fail(ErrorCode::kInvalidArgument, "data-parallel training: the world size " + std::to_string(o.world_size) +
                                          " is outside 1.." + std::to_string(kMaxTrainingRanks));
  if (o.rank < 0 || o.rank >= o.world_size)
    fail(ErrorCode::kInvalidArgument, "data-parallel training: rank " + std::to_string(o.rank) +
                                          " is outside 0.." + std::to_string(o.world_size - 1));
  if (o.master_port < 1 || o.master_port > 65535)
    fail(ErrorCode::kInvalidArgument,
         "data-parallel training: the port " + std::to_string(o.master_port) + " is outside 1..65535");
  if (o.master_addr.empty()) fail(ErrorCode::kInvalidArgument, "data-parallel training: no rendezvous address");
  if (!(o.timeout_seconds >= kMinTrainingTimeoutSeconds && o.timeout_seconds <= kMaxTrainingTimeoutSeconds))
    fail(ErrorCode::kInvalidArgument, "data-parallel training: the timeout is outside 1 s..24 h");
  const auto timeout = milliseconds(o.timeout_seconds);
  const std::string rendezvous = where(o);
  try {
    c10d::TCPStoreOptions store_options;
    store_options.port = static_cast<uint16_t>(o.master_port);
    store_options.isServer = o.rank == 0;
    store_options.numWorkers = static_cast<size_t>(o.world_size);
    store_options.waitWorkers = false;
    store_options.timeout = timeout;
    store_ = c10::make_intrusive<c10d::TCPStore>(o.master_addr, store_options);
    store_options.isServer = false;
    heartbeat_store_ = c10::make_intrusive<c10d::TCPStore>(o.master_addr, store_options);
  } catch (const std::exception& e) {
    fail(ErrorCode::kIo, "data-parallel training: rank " + std::to_string(o.rank) +
                             (o.rank == 0 ? " cannot host the rendezvous at " : " cannot reach the rendezvous at ") +
                             rendezvous + " within " + std::to_string(static_cast<int>(o.timeout_seconds)) +
                             " s (" + e.what() + ")");
  }
  try {
#ifdef C2G2_HAVE_NCCL
    if (o.cuda) {  // GPUs talk over NCCL; its collectives take GPU tensors only
      auto nccl = c10d::ProcessGroupNCCL::Options::create();
      nccl->timeout = timeout;
      group_ = c10::make_intrusive<c10d::ProcessGroupNCCL>(store_, o.rank, o.world_size, nccl);
      device_ = torch::Device(torch::kCUDA, static_cast<c10::DeviceIndex>(
                                                o.local_rank % static_cast<int>(torch::cuda::device_count())));
    }
#endif
    if (!group_) group_ = gloo_group(store_, o, timeout);
  } catch (const std::exception& e) {
    fail(ErrorCode::kIo, "data-parallel training: rank " + std::to_string(o.rank) + " of " +
                             std::to_string(o.world_size) + " could not join the others through " + rendezvous +
                             " within " + std::to_string(static_cast<int>(o.timeout_seconds)) + " s (" + e.what() +
                             ")");
  }
  heartbeat_ = std::thread([this] {
    int64_t beat = 0;
    while (!stopping_.load()) {
      try {
        heartbeat_store_->set(rank_key("alive", options_.rank), std::vector<uint8_t>(8, static_cast<uint8_t>(++beat)));
      } catch (const std::exception&) {
        return;  // the store is gone: the next collective reports it
      }
      for (auto waited = std::chrono::milliseconds(0); waited < kHeartbeatPeriod && !stopping_.load();
           waited += std::chrono::milliseconds(50))
        std::this_thread::sleep_for(std::chrono::milliseconds(50));
    }
  });
}

DataParallelGroup::~DataParallelGroup() {
  stopping_.store(true);
  if (heartbeat_.joinable()) heartbeat_.join();
}

void DataParallelGroup::report_failure(const std::string& message) noexcept {
  try {
    const std::string text = message.substr(0, 1000);
    store_->set(rank_key("failed", options_.rank), std::vector<uint8_t>(text.begin(), text.end()));
  } catch (...) {
  }
}

// The ranks that reported a failure, else those whose heartbeat stopped.
std::string DataParallelGroup::failed_ranks() {
  std::string reported, silent;
  try {
    std::vector<std::string> before(options_.world_size);
    for (int r = 0; r < options_.world_size; ++r) {
      if (r == options_.rank) continue;
      if (store_->check({rank_key("failed", r)}))
        reported += (reported.empty() ? "rank " : "; rank ") + std::to_string(r) + " failed: " +
                    text_of(store_->get(rank_key("failed", r)));
      else if (store_->check({rank_key("alive", r)}))
        before[r] = text_of(store_->get(rank_key("alive", r)));
    }
    if (!reported.empty()) return reported;
    std::this_thread::sleep_for(kHeartbeatPeriod * 4);
    for (int r = 0; r < options_.world_size; ++r) {
      if (r == options_.rank) continue;
      const bool alive = store_->check({rank_key("alive", r)}) && text_of(store_->get(rank_key("alive", r))) != before[r];
      if (!alive) silent += (silent.empty() ? "rank " : ", rank ") + std::to_string(r);
    }
  } catch (const std::exception&) {
    return "rank 0 (it hosts the rendezvous at " + where(options_) + ") stopped";
  }
  return silent.empty() ? std::string() : silent + " stopped";
}

void DataParallelGroup::fail_collective(const char* what, const std::string& cause) {
  const std::string culprit = options_.rank == 0 || options_.world_size > 1 ? failed_ranks() : std::string();
  fail(ErrorCode::kIo, "data-parallel training: rank " + std::to_string(options_.rank) + " stopped: " +
                           (culprit.empty() ? std::string("the ") + what + " failed" : culprit) + " (" + cause + ")");
}

void DataParallelGroup::run(const std::function<void()>& collective, const char* what) {
  const auto started = std::chrono::steady_clock::now();
  try {
    collective();
    communication_seconds_ += std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
  } catch (const Error&) {
    throw;
  } catch (const std::exception& e) {
    fail_collective(what, e.what());
  }
}

void DataParallelGroup::average(const std::vector<torch::Tensor>& tensors) {
  if (size() == 1 || tensors.empty()) return;
  torch::NoGradGuard no_grad;
  size_t begin = 0;
  while (begin < tensors.size()) {
    size_t end = begin;
    int64_t bytes = 0;
    std::vector<torch::Tensor> flat;
    const auto size_of = [](const torch::Tensor& t) { return t.numel() * static_cast<int64_t>(t.element_size()); };
    while (end < tensors.size() && (end == begin || bytes + size_of(tensors[end]) <= kBucketBytes)) {
      bytes += size_of(tensors[end]);
      flat.push_back(tensors[end].reshape({-1}));
      ++end;
    }
    std::vector<torch::Tensor> bucket = {torch::cat(flat).to(device_)};
    run([&] { group_->allreduce(bucket)->wait(); }, "gradient all-reduce");
    bucket[0].div_(static_cast<double>(size()));
    int64_t at = 0;
    for (size_t i = begin; i < end; ++i) {
      const int64_t n = tensors[i].numel();
      tensors[i].copy_(bucket[0].slice(0, at, at + n).view_as(tensors[i]));
      at += n;
    }
    begin = end;
  }
}

void DataParallelGroup::sum(torch::Tensor& tensor) {
  if (size() == 1) return;
  std::vector<torch::Tensor> one = {tensor.to(device_)};
  run([&] { group_->allreduce(one)->wait(); }, "all-reduce");
  if (!one[0].is_same(tensor)) tensor.copy_(one[0]);
}

torch::Tensor DataParallelGroup::gather_rows(const torch::Tensor& local) {
  if (size() == 1) return local;
  std::vector<torch::Tensor> input = {local.contiguous().to(device_)};
  std::vector<std::vector<torch::Tensor>> output(1);
  for (int r = 0; r < size(); ++r) output[0].push_back(torch::empty_like(input[0]));
  run([&] { group_->allgather(output, input)->wait(); }, "all-gather");
  return torch::cat(output[0], 0).to(local.device());
}

std::string DataParallelGroup::broadcast_bytes(const std::string& bytes) {
  if (size() == 1) return bytes;
  std::vector<torch::Tensor> length = {torch::tensor({static_cast<int64_t>(bytes.size())}, torch::kInt64).to(device_)};
  run([&] { group_->broadcast(length)->wait(); }, "broadcast");
  const int64_t n = length[0].item<int64_t>();
  torch::Tensor host = torch::empty({std::max<int64_t>(n, 1)}, torch::kUInt8);
  if (rank() == 0 && n > 0) std::memcpy(host.data_ptr(), bytes.data(), static_cast<size_t>(n));
  std::vector<torch::Tensor> data = {host.to(device_)};
  run([&] { group_->broadcast(data)->wait(); }, "broadcast");
  host = data[0].cpu();
  return std::string(static_cast<const char*>(host.data_ptr()), static_cast<size_t>(n));
}

void DataParallelGroup::barrier() {
  if (size() == 1) return;
  run([&] { group_->barrier()->wait(); }, "barrier");
}

}  // namespace c2g2
