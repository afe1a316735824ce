#include "training/training_loop.h"

#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "core/error.h"
#include "core/seed_mix.h"
#include "io/atomic_file.h"
#include "training/data_parallel.h"
#include "training/parameter_average.h"

namespace c2g2 {
namespace {

constexpr uint64_t kValidationSalt = 0x5A17DA7E0F00D5ull;
constexpr uint64_t kMaxLogBytes = uint64_t(1) << 30;

using Clock = std::chrono::steady_clock;

std::string format_number(double x) {
  std::ostringstream s;
  s.precision(7);
  s << x;
  return s.str();
}

// Loss of the whole split in evaluation mode, with fixed draws, so the value
// is comparable between log rows and does not disturb training. With a
// group each rank scores every ranks-th chunk and the sums are added up.
double validation_loss(StageTrainer& stage, const TrainingClips& clips, int64_t batch, uint64_t seed,
                       DataParallelGroup* group) {
  torch::NoGradGuard no_grad;
  stage.set_training(false);
  const int64_t ranks = group ? group->size() : 1, rank = group ? group->rank() : 0;
  double sum = 0.0;
  int64_t chunk = 0;
  for (int64_t begin = 0; begin < clips.size(); begin += batch, ++chunk) {
    if (chunk % ranks != rank) continue;
    const int64_t end = std::min(clips.size(), begin + batch);
    torch::manual_seed(mix_seed(seed ^ kValidationSalt, static_cast<uint64_t>(chunk)));
    sum += stage.batch_loss(clips.slice(begin, end), BatchShard{}).total.item<double>() *
           static_cast<double>(end - begin);
  }
  if (group) {
    torch::Tensor total = torch::tensor({sum}, torch::kFloat64);
    group->sum(total);
    sum = total.item<double>();
  }
  stage.set_training(true);
  return sum / static_cast<double>(clips.size());
}

// The running statistics of the BatchNorm layers now training: averaged
// across the ranks with the gradients, so every rank keeps the same.
std::vector<torch::Tensor> training_statistics(torch::nn::Module& module) {
  std::vector<torch::Tensor> stats;
  for (const auto& m : module.modules(/*include_self=*/true)) {
    if (!m->is_training()) continue;
    for (const auto& b : m->named_buffers(/*recurse=*/false))
      if ((b.key() == "running_mean" || b.key() == "running_var") && b.value().is_floating_point())
        stats.push_back(b.value());
  }
  return stats;
}

// Every rank must hold the same model: the sum of its parameters and
// buffers (the quantiser's codebook among them), compared across the ranks
// bit for bit whenever rank 0 writes a checkpoint.
void require_same_model(DataParallelGroup& group, torch::nn::Module& module, int64_t step) {
  torch::NoGradGuard no_grad;
  double sum = 0.0;
  for (const auto& p : module.parameters()) sum += p.to(torch::kFloat64).sum().item<double>();
  for (const auto& b : module.buffers())
    if (b.is_floating_point()) sum += b.to(torch::kFloat64).sum().item<double>();
  const torch::Tensor all = group.gather_rows(torch::tensor({sum}, torch::kFloat64));
  for (int r = 1; r < group.size(); ++r)
    if (all[r].item<double>() != all[0].item<double>())
      fail(ErrorCode::kInternal, "data-parallel training: rank " + std::to_string(r) + "'s model differs from rank 0's at step " +
                                     std::to_string(step));
}

// Averages this step's gradients (and running statistics) across the ranks.
// A gradient left undefined on every rank stays undefined (Adam skips it, as
// in one process); one defined on some ranks counts as zero on the others.
void average_gradients(DataParallelGroup& group, const std::vector<torch::Tensor>& params,
                       const std::vector<torch::Tensor>& statistics, std::vector<double>& scalars) {
  std::vector<double> defined;
  for (const auto& p : params) defined.push_back(p.grad().defined() ? 1.0 : 0.0);
  std::vector<double> all = scalars;
  all.insert(all.end(), defined.begin(), defined.end());
  torch::Tensor small = torch::tensor(all, torch::kFloat64);
  group.sum(small);
  const double* reduced = small.data_ptr<double>();
  for (size_t i = 0; i < scalars.size(); ++i) scalars[i] = reduced[i] / static_cast<double>(group.size());
  std::vector<torch::Tensor> tensors;
  for (size_t i = 0; i < params.size(); ++i) {
    if (reduced[scalars.size() + i] == 0.0) continue;
    torch::Tensor p = params[i];
    if (!p.grad().defined()) p.mutable_grad() = torch::zeros_like(p);
    tensors.push_back(p.grad());
  }
  tensors.insert(tensors.end(), statistics.begin(), statistics.end());
  group.average(tensors);
}

// The log as text, keeping the header and the rows of steps ≤ `last_step`
// (what a resumed run has not redone yet).
std::string log_rows_up_to(const std::string& path, int64_t last_step) {
  std::error_code ec;
  if (!std::filesystem::exists(path, ec)) return std::string();
  std::istringstream in(read_file(path, kMaxLogBytes));
  std::string line, kept;
  bool header = true;
  while (std::getline(in, line)) {
    if (!header) {
      const int64_t step = std::strtoll(line.c_str(), nullptr, 10);
      if (step > last_step) break;
    }
    kept += line + "\n";
    header = false;
  }
  return kept;
}

class LossLog {
 public:
  LossLog(const std::string& path, const std::vector<std::string>& parts) : path_(path) {
    header_ = "step,epoch,lr,loss";
    for (const auto& p : parts) header_ += "," + p;
    header_ += ",grad_norm,validation_loss,seconds\n";
  }
  // Returns the loss of the last row kept (0 without rows).
  double start(int64_t resumed_step) {
    std::string text = resumed_step > 0 ? log_rows_up_to(path_, resumed_step) : std::string();
    if (text.rfind(header_, 0) != 0) text = header_;
    write_file_atomic(path_, text);
    out_.open(path_, std::ios::app);
    if (!out_) fail(ErrorCode::kIo, path_ + ": cannot append to the training log");
    return last_row_loss(text);
  }
  void row(int64_t step, int64_t epoch, double lr, const std::vector<double>& means, double grad_norm,
           double validation, double seconds) {
    out_ << step << ',' << epoch << ',' << format_number(lr);
    for (double m : means) out_ << ',' << format_number(m);
    out_ << ',' << format_number(grad_norm) << ',';
    if (validation >= 0.0) out_ << format_number(validation);
    out_ << ',' << format_number(seconds) << '\n';
    out_.flush();
    if (!out_) fail(ErrorCode::kIo, path_ + ": cannot write the training log");
  }

 private:
  // The "loss" column (the fourth) of the text's last row; 0 without rows.
  static double last_row_loss(const std::string& text) {
    const size_t end = text.find_last_not_of('\n');
    const size_t begin = text.rfind('\n', end);
    if (end == std::string::npos || begin == std::string::npos) return 0.0;
    std::istringstream row(text.substr(begin + 1, end - begin));
    std::string cell;
    for (int col = 0; std::getline(row, cell, ','); ++col)
      if (col == 3) return std::strtod(cell.c_str(), nullptr);
    return 0.0;
  }

  std::string path_, header_;
  std::ofstream out_;
};

// The module's buffers, to put back after a validation with the average.
std::vector<torch::Tensor> copy_buffers(torch::nn::Module& module) {
  std::vector<torch::Tensor> copies;
  for (const auto& b : module.buffers()) copies.push_back(b.detach().clone());
  return copies;
}

void restore_buffers(torch::nn::Module& module, const std::vector<torch::Tensor>& copies) {
  torch::NoGradGuard no_grad;
  auto buffers = module.buffers();
  for (size_t i = 0; i < buffers.size(); ++i) buffers[i].copy_(copies[i]);
}

double gradient_norm(const std::vector<torch::Tensor>& params) {
  double sq = 0.0;
  for (const auto& p : params)
    if (p.grad().defined()) sq += p.grad().pow(2).sum().item<double>();
  return std::sqrt(sq);
}

// 32 or 64: the floating-point type the stage trains in (recipe precision).
int64_t float_bits(torch::nn::Module& module) {
  for (const auto& p : module.parameters()) return p.element_size() * 8;
  return 32;
}

std::string precision_name(int64_t bits) { return "float" + std::to_string(bits); }

// Module::save's layout from CPU copies, so a GPU run's checkpoint loads anywhere.
void save_module(const torch::nn::Module& module, torch::serialize::OutputArchive& archive) {
  for (const auto& p : module.named_parameters(/*recurse=*/false)) archive.write(p.key(), p.value().cpu());
  for (const auto& b : module.named_buffers(/*recurse=*/false)) archive.write(b.key(), b.value().cpu(), /*is_buffer=*/true);
  for (const auto& child : module.named_children()) {
    torch::serialize::OutputArchive child_archive(archive.compilation_unit());
    save_module(*child.value(), child_archive);
    archive.write(child.key(), child_archive);
  }
}

// Adam's moments onto `device` (off the GPU while a checkpoint is written).
void move_adam_state(torch::optim::Adam& optimizer, const torch::Device& device) {
  for (auto& item : optimizer.state()) {
    auto& s = static_cast<torch::optim::AdamParamState&>(*item.second);
    s.exp_avg(s.exp_avg().to(device));
    s.exp_avg_sq(s.exp_avg_sq().to(device));
    if (s.max_exp_avg_sq().defined()) s.max_exp_avg_sq(s.max_exp_avg_sq().to(device));
  }
}

struct LoopState {
  int64_t step = 0;
  std::vector<double> interval_sum;  // loss, parts..., grad_norm
  int64_t interval_count = 0;
};

void save_checkpoint(const std::string& path, StageTrainer& stage, torch::optim::Adam& optimizer,
                     const ParameterAverage* average, const LoopState& state, const torch::Device& device) {
  torch::serialize::OutputArchive archive, model, optim, extra, averaged;
  archive.write("step", torch::tensor(state.step, torch::kInt64));
  archive.write("interval_sum", torch::tensor(state.interval_sum, torch::kFloat64));
  archive.write("interval_count", torch::tensor(state.interval_count, torch::kInt64));
  archive.write("float_bits", torch::tensor(float_bits(stage.checkpoint_module()), torch::kInt64));
  save_module(stage.checkpoint_module(), model);
  if (!device.is_cpu()) move_adam_state(optimizer, torch::kCPU);
  optimizer.save(optim);
  if (!device.is_cpu()) move_adam_state(optimizer, device);
  stage.save_extra(extra);
  archive.write("model", model);
  archive.write("optimizer", optim);
  archive.write("extra", extra);
  if (average) {
    average->save(averaged);
    archive.write("parameter_average", averaged);
  }
  // Serialised in memory, then written by the atomic writer: a full disk is a
  // kIo error naming the file, never an exception out of libtorch's writer,
  // and the previous checkpoint stays whole.
  std::string bytes;
  archive.save_to([&bytes](const void* data, size_t size) {
    bytes.append(static_cast<const char*>(data), size);
    return size;
  });
  write_file_atomic(path, bytes);
}

// `bytes`: the checkpoint file's content (read by rank 0, sent to every rank).
LoopState load_checkpoint(const std::string& path, const std::string& bytes, StageTrainer& stage,
                          torch::optim::Optimizer& optimizer, ParameterAverage* average, size_t expected_sums,
                          const torch::Device& device) {
  torch::serialize::InputArchive archive, model, optim, extra, averaged;
  LoopState state;
  try {
    archive.load_from(bytes.data(), bytes.size(), device);  // saved from the CPU, loaded where training runs
    // Written before checkpoints recorded it: float32.
    torch::Tensor bits;
    const int64_t saved_bits = archive.try_read("float_bits", bits) ? bits.item<int64_t>() : 32;
    const int64_t recipe_bits = float_bits(stage.checkpoint_module());
    if (saved_bits != recipe_bits)
      fail(ErrorCode::kModelIncompatible, path + ": the checkpoint trained in " + precision_name(saved_bits) +
                                              ", the recipe's precision is " + precision_name(recipe_bits) +
                                              "; resume with the precision it started with, or --restart");
    torch::Tensor step, sums, count;  // fresh tensors: read() into a defined one keeps its dtype
    archive.read("step", step);
    state.step = step.item<int64_t>();
    archive.read("interval_sum", sums);
    if (sums.numel() != static_cast<int64_t>(expected_sums)) throw std::runtime_error("its losses do not match this stage");
    sums = sums.to(torch::kFloat64).contiguous();
    state.interval_sum.assign(sums.data_ptr<double>(), sums.data_ptr<double>() + sums.numel());
    archive.read("interval_count", count);
    state.interval_count = count.item<int64_t>();
    archive.read("model", model);
    archive.read("optimizer", optim);
    archive.read("extra", extra);
    stage.checkpoint_module().load(model);
    optimizer.load(optim);
    stage.load_extra(extra);
    if (average) {
      archive.read("parameter_average", averaged);
      average->load(averaged);
    }
  } catch (const c10::Error& e) {
    fail(ErrorCode::kModelIncompatible, path + ": not a checkpoint of this stage and recipe (" +
                                            std::string(e.what_without_backtrace()) + ")");
  } catch (const std::runtime_error& e) {
    if (dynamic_cast<const Error*>(&e)) throw;
    fail(ErrorCode::kModelIncompatible, path + ": not a checkpoint of this stage and recipe (" + e.what() + ")");
  }
  return state;
}

}  // namespace

std::string training_log_path(const std::string& work_dir, TrainingStage stage) {
  return (std::filesystem::path(work_dir) / (std::string(training_stage_name(stage)) + "_log.csv")).string();
}

std::string training_checkpoint_path(const std::string& work_dir, TrainingStage stage) {
  return (std::filesystem::path(work_dir) / (std::string(training_stage_name(stage)) + "_checkpoint.pt")).string();
}

double scheduled_learning_rate(const OptimizerRecipe& o, int64_t step, int64_t total) {
  if (o.warmup_steps > 0 && step < o.warmup_steps)
    return o.lr * static_cast<double>(step + 1) / static_cast<double>(o.warmup_steps);
  if (o.schedule == LearningRateSchedule::kConstant) return o.lr;
  const double span = static_cast<double>(std::max<int64_t>(1, total - o.warmup_steps - 1));
  const double progress = std::min(1.0, static_cast<double>(step - o.warmup_steps) / span);
  const double cosine = 0.5 * (1.0 + std::cos(M_PI * progress));
  return o.lr * (o.final_lr_fraction + (1.0 - o.final_lr_fraction) * cosine);
}

void require_one_batch(const TrainingClips& train_clips, const TrainingRecipe& recipe, const std::string& label) {
  if (train_clips.size() < recipe.batch_size)
    fail(ErrorCode::kInvalidArgument, label + ": the training split has " + std::to_string(train_clips.size()) +
                                          " clips, fewer than one batch of " + std::to_string(recipe.batch_size));
}

TrainingRunReport run_training(StageTrainer& stage, const TrainingRecipe& recipe, const TrainingClips& train_clips,
                               const TrainingClips* validation_clips, const TrainingRunOptions& options) {
  const int64_t n = train_clips.size(), batch = recipe.batch_size;
  const torch::Device device = train_clips.dir_vec.device();  // the stage's (TrainingPlacement)
  require_one_batch(train_clips, recipe, "training");
  DataParallelGroup* group = options.group && options.group->size() > 1 ? options.group : nullptr;
  const int ranks = group ? group->size() : 1, rank = group ? group->rank() : 0;
  const bool lead = rank == 0;  // writes the log and the checkpoints
  if (group && !stage.supports_data_parallel())
    fail(ErrorCode::kInvalidArgument, std::string("data-parallel training covers the vqvae and ldm stages; train the ") +
                                          training_stage_name(recipe.stage) + " stage in one process");
  if (batch % ranks != 0)
    fail(ErrorCode::kInvalidArgument, "data-parallel training: the recipe's batch_size " + std::to_string(batch) +
                                          " does not divide among " + std::to_string(ranks) + " ranks");
  const int64_t local_batch = batch / ranks;
  if (group) stage.join_group(*group);
  if (stage.needs_audio() && !train_clips.audio.defined())
    fail(ErrorCode::kInternal, "training: the stage needs audio but the clips were loaded without it");
  TrainingClips train = stage.prepare_clips(train_clips);
  TrainingClips prepared_validation = validation_clips ? stage.prepare_clips(*validation_clips) : TrainingClips();
  const TrainingClips* validation = validation_clips ? &prepared_validation : nullptr;
  const int64_t per_epoch = n / batch;  // drop_last, as the official loaders
  TrainingRunReport report;
  report.total_steps = recipe.steps > 0 ? recipe.steps : recipe.epochs * per_epoch;

  std::error_code ec;
  if (lead) std::filesystem::create_directories(options.work_dir, ec);
  if (ec) fail(ErrorCode::kIo, options.work_dir + ": cannot create directory: " + ec.message());

  std::vector<torch::Tensor> params = stage.trainable_parameters();
  const OptimizerRecipe& o = recipe.optimizer;
  torch::optim::Adam optimizer(
      params, torch::optim::AdamOptions(o.lr).betas({o.beta1, o.beta2}).weight_decay(o.weight_decay));
  std::unique_ptr<ParameterAverage> average;
  if (recipe.ema_decay > 0.0) average = std::make_unique<ParameterAverage>(params, recipe.ema_decay);

  const std::vector<std::string> parts = stage.loss_names();
  LoopState state;
  state.interval_sum.assign(parts.size() + 2, 0.0);
  const std::string checkpoint = training_checkpoint_path(options.work_dir, recipe.stage);
  constexpr uint64_t kMaxCheckpointBytes = uint64_t(64) << 30;
  std::string checkpoint_bytes;
  if (lead && options.resume && std::filesystem::exists(checkpoint, ec))
    checkpoint_bytes = read_file(checkpoint, kMaxCheckpointBytes);
  if (group) checkpoint_bytes = group->broadcast_bytes(checkpoint_bytes);  // any number of ranks resumes it
  if (!checkpoint_bytes.empty()) {
    state = load_checkpoint(checkpoint, checkpoint_bytes, stage, optimizer, average.get(), state.interval_sum.size(),
                            device);
    checkpoint_bytes = std::string();
    if (state.step > report.total_steps)
      fail(ErrorCode::kInvalidArgument, checkpoint + ": the checkpoint is at step " + std::to_string(state.step) +
                                            ", past the recipe's " + std::to_string(report.total_steps) + " steps");
    report.resumed = true;
    report.resumed_from_step = state.step;
  }
  std::unique_ptr<LossLog> log;
  double logged_loss = 0.0;
  if (lead) {
    log = std::make_unique<LossLog>(training_log_path(options.work_dir, recipe.stage), parts);
    logged_loss = log->start(state.step);
  }

  const auto started = Clock::now();
  auto seconds = [&] { return std::chrono::duration<double>(Clock::now() - started).count(); };
  auto interrupt = [&](bool cancelled) {
    if (lead) save_checkpoint(checkpoint, stage, optimizer, average.get(), state, device);
    if (cancelled) fail(ErrorCode::kCancelled, "training cancelled at step " + std::to_string(state.step) +
                                                   "; resume from " + checkpoint);
  };

  // Scored as the pack will get the weights; with an average the live model is
  // put back as it was, so training does not notice.
  auto validate_now = [&] {
    if (!average) return validation_loss(stage, *validation, batch, recipe.seed, group);
    const std::vector<torch::Tensor> live_buffers = copy_buffers(stage.checkpoint_module());
    average->swap();
    stage.recompute_statistics(train);
    const double value = validation_loss(stage, *validation, batch, recipe.seed, group);
    average->swap();
    restore_buffers(stage.checkpoint_module(), live_buffers);
    return value;
  };
  const bool has_validation = validation && validation->size() > 0;

  bool frozen = false;
  auto freeze_when_due = [&] {
    if (frozen || stage.freeze_step() <= 0 || state.step < stage.freeze_step()) return;
    stage.freeze();
    train = stage.prepare_clips(train);
    if (validation_clips) prepared_validation = stage.prepare_clips(prepared_validation);
    frozen = true;
  };

  int64_t cached_epoch = -1;
  std::vector<int64_t> order;
  bool cancel_requested = false;  // by some rank, known to every rank after the step's all-reduce
  stage.set_training(true);
  while (state.step < report.total_steps) {
    freeze_when_due();
    if (group ? cancel_requested : options.cancel && options.cancel->load() != 0) interrupt(true);
    if (options.stop_after_steps > 0 && state.step >= options.stop_after_steps) {
      interrupt(false);
      report.steps_done = state.step;
      report.seconds = seconds();
      if (group) report.communication_seconds = group->communication_seconds();
      return report;
    }
    const int64_t epoch = state.step / per_epoch, position = state.step % per_epoch;
    if (epoch != cached_epoch) {
      order = epoch_order(n, recipe.seed, epoch);
      cached_epoch = epoch;
    }
    // This rank's contiguous part of the step's rows of the seeded order.
    torch::Tensor rows =
        torch::from_blob(order.data() + position * batch + rank * local_batch, {local_batch}, torch::kInt64)
            .to(device);
    const TrainingClips clips = train.select(rows);
    BatchShard shard;
    if (group) shard = {rank * local_batch, batch, rank, ranks};

    torch::manual_seed(mix_seed(recipe.seed, static_cast<uint64_t>(state.step)));
    const double lr = scheduled_learning_rate(o, state.step, report.total_steps);
    for (auto& group : optimizer.param_groups()) static_cast<torch::optim::AdamOptions&>(group.options()).lr(lr);
    optimizer.zero_grad();
    stage.begin_step(state.step);
    StageLosses losses = stage.batch_loss(clips, shard);
    losses.total.backward();
    // The loss, its parts and whether a cancel was asked for, averaged.
    std::vector<double> scalars = {losses.total.item<double>()};
    for (const auto& part : losses.parts) scalars.push_back(part.item<double>());
    if (group) {
      scalars.push_back(options.cancel && options.cancel->load() != 0 ? 1.0 : 0.0);
      average_gradients(*group, params, training_statistics(stage.checkpoint_module()), scalars);
      cancel_requested = scalars.back() > 0.0;
      scalars.pop_back();
    }
    const double loss = scalars[0];
    if (!std::isfinite(loss))
      fail(ErrorCode::kInternal, "training diverged at step " + std::to_string(state.step) +
                                     " (the loss is not finite); lower the learning rate or resume from " +
                                     checkpoint);
    const double grad_norm = o.grad_clip_norm > 0.0 ? torch::nn::utils::clip_grad_norm_(params, o.grad_clip_norm)
                                                    : gradient_norm(params);
    optimizer.step();
    if (average) average->update(state.step);

    state.interval_sum[0] += loss;
    for (size_t i = 0; i < losses.parts.size(); ++i) state.interval_sum[i + 1] += scalars[i + 1];
    state.interval_sum.back() += grad_norm;
    ++state.interval_count;
    ++state.step;

    const bool last = state.step == report.total_steps;
    if (state.step % recipe.log_every_steps == 0 || last) {
      double validation_value = -1.0;
      const bool validate = has_validation && (last || (recipe.validate_every_steps > 0 &&
                                                         state.step % recipe.validate_every_steps == 0));
      if (validate) validation_value = validate_now();
      std::vector<double> means;
      for (size_t i = 0; i + 1 < state.interval_sum.size(); ++i)
        means.push_back(state.interval_sum[i] / static_cast<double>(state.interval_count));
      const double mean_grad = state.interval_sum.back() / static_cast<double>(state.interval_count);
      if (lead) log->row(state.step, state.step / per_epoch, lr, means, mean_grad, validation_value, seconds());
      report.final_loss = means[0];
      if (last) report.validation_loss = validation_value;
      std::fill(state.interval_sum.begin(), state.interval_sum.end(), 0.0);
      state.interval_count = 0;
      if (options.progress && lead)
        options.progress({state.step, report.total_steps, state.step / per_epoch, means[0], seconds()});
    }
    if (state.step % recipe.checkpoint_every_steps == 0 || last) {
      if (group) require_same_model(*group, stage.checkpoint_module(), state.step);
      if (lead) save_checkpoint(checkpoint, stage, optimizer, average.get(), state, device);
    }
  }
  freeze_when_due();  // a resumed finished run validates as it ended
  if (report.resumed && report.resumed_from_step == report.total_steps) {
    // A finished run written again: its last logged loss, its validation anew.
    report.final_loss = logged_loss;
    if (has_validation) report.validation_loss = validate_now();
  }
  if (average) {  // the stage writes what is live
    average->swap();
    stage.recompute_statistics(train);
  }
  stage.set_training(false);
  report.steps_done = state.step;
  report.finished = true;
  report.seconds = seconds();
  if (group) report.communication_seconds = group->communication_seconds();
  return report;
}

}  // namespace c2g2
