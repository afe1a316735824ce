// c2g2.hpp: a header-only C++17 wrapper over the C ABI of c2g2.h. It adds no
// behaviour: move-only owners of the C handles, c2g2::Error (the status and
// the library's message) for every failing call, std::vector / std::string
// results for the "query the count, then fill" calls, and a std::function
// progress callback. The C handle of any object is get(); use the C functions
// directly for whatever this header leaves out.
//
//   c2g2::Model model = c2g2::Model::load("pack.c2g2");
//   c2g2::Session session(model);
//   session.set_speech_file("speech.wav");
//   c2g2::RunOptions options;
//   options.sampler = C2G2_SAMPLER_DDIM;
//   c2g2::Take take = session.generate(options);
//   take.unit.write_file("take.json");
//
// Retargeting and export are in c2g2/c2g2_plugin.hpp.
#ifndef C2G2_C2G2_HPP
#define C2G2_C2G2_HPP

#include <cstddef>
#include <cstdint>
#include <exception>
#include <functional>
#include <memory>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "c2g2/c2g2.h"

namespace c2g2 {
// The wrapper's own inline namespace: users write c2g2::Model, while its
// symbols stay apart from the SDK's internal c2g2:: types (c2g2::Error,
// c2g2::Motion, ...) in programs that also link the runtime statically.
inline namespace cxx {

// A failing C call: status() is its c2g2_status, what() the calling thread's
// last error message, copied when the call failed.
class Error : public std::runtime_error {
 public:
  Error(c2g2_status status, const std::string& message) : std::runtime_error(message), status_(status) {}
  c2g2_status status() const noexcept { return status_; }

 private:
  c2g2_status status_;
};

// Throws c2g2::Error unless `status` is C2G2_OK. Call it right after the C
// call, on the same thread (the message is per thread).
inline void check(c2g2_status status) {
  if (status != C2G2_OK) throw Error(status, c2g2_last_error_message());
}

namespace detail {

template <typename T, void (*Destroy)(T*)>
struct Deleter {
  void operator()(T* object) const noexcept { Destroy(object); }
};
template <typename T, void (*Destroy)(T*)>
using Owner = std::unique_ptr<T, Deleter<T, Destroy>>;

// The move-only owner of one C object, the base of the wrapper classes.
template <typename T, void (*Destroy)(T*)>
class Handle {
 public:
  using element_type = T;
  Handle() = default;
  explicit Handle(T* adopted) noexcept : owner_(adopted) {}
  T* get() const noexcept { return owner_.get(); }
  T* release() noexcept { return owner_.release(); }
  explicit operator bool() const noexcept { return bool(owner_); }

 private:
  Owner<T, Destroy> owner_;
};

// The "call with NULL to learn the count, then fill" protocol; `fill` is
// fill(T* dst, size_t capacity, size_t* written).
template <typename T, typename Fill>
std::vector<T> query_then_fill(Fill&& fill) {
  size_t count = 0;
  check(fill(nullptr, 0, &count));
  std::vector<T> out(count);
  if (count > 0) check(fill(out.data(), out.size(), &count));
  out.resize(count);
  return out;
}

inline std::string text(const char* value) { return value ? value : ""; }

// The wrapper of the object create(args..., &out) makes.
template <typename Wrapper, typename... Params, typename... Args>
Wrapper make(c2g2_status (*create)(Params...), Args... args) {
  typename Wrapper::element_type* object = nullptr;
  check(create(args..., &object));
  return Wrapper(object);
}

// What a C getter getter(object, &out) stores.
template <typename Object, typename T, typename Pointer>
T value(c2g2_status (*getter)(const Object*, T*), Pointer* object) {
  T out{};
  check(getter(object, &out));
  return out;
}

}  // namespace detail

inline std::string version_string() { return c2g2_version_string(); }
inline int32_t version_number() { return c2g2_version_number(); }

// The ABI version and every struct of c2g2.h against the library (throws on a
// mismatch). c2g2_plugin.hpp's check_plugin_abi also checks the plugin's.
// static, as the C helper it calls is: each file that uses it gets its own.
static inline void check_abi() { check(c2g2_check_abi_structs_()); }

inline void set_compute_threads(int32_t threads) { check(c2g2_set_compute_threads(threads)); }

// Onset times in seconds of mono speech.
inline std::vector<double> detect_onsets(const float* samples, int64_t count, int32_t sample_rate) {
  return detail::query_then_fill<double>([&](double* dst, size_t capacity, size_t* written) {
    return c2g2_detect_onsets(samples, count, sample_rate, dst, capacity, written);
  });
}
inline std::vector<double> detect_onsets(const std::vector<float>& samples, int32_t sample_rate) {
  return detect_onsets(samples.data(), int64_t(samples.size()), sample_rate);
}

// c2g2_run_options with every field at its default (c2g2_run_options_init);
// set the fields to change.
struct RunOptions : c2g2_run_options {
  RunOptions() noexcept : c2g2_run_options() { c2g2_run_options_init(this); }
};

// What c2g2_model_option_limits fills in, ready to be filled.
struct OptionLimits : c2g2_option_limits {
  OptionLimits() noexcept : c2g2_option_limits() { c2g2_option_limits_init(this); }
};

class Model : public detail::Handle<c2g2_model, c2g2_model_destroy> {
 public:
  using Handle::Handle;

  static Model load(const std::string& pack_dir) {
    return detail::make<Model>(c2g2_model_load_from_file, pack_dir.c_str());
  }
  static Model load_from_memory(const std::string& manifest_json, const void* weights, size_t weights_size,
                                const char* label = nullptr) {
    return detail::make<Model>(c2g2_model_load_from_memory, manifest_json.data(), manifest_json.size(), weights,
                               weights_size, label);
  }
  static Model load_from_reader(const c2g2_model_reader& reader, const char* label = nullptr) {
    return detail::make<Model>(c2g2_model_load_from_reader, &reader, label);
  }

  std::string name() const { return detail::text(detail::value(c2g2_model_name, get())); }
  std::string skeleton() const { return detail::text(detail::value(c2g2_model_skeleton, get())); }
  std::string manifest_json() const { return detail::text(detail::value(c2g2_model_manifest_json, get())); }
  double fps() const { return detail::value(c2g2_model_fps, get()); }
  int32_t pose_dim() const { return detail::value(c2g2_model_pose_dim, get()); }
  int32_t seed_frame_count() const { return detail::value(c2g2_model_seed_frame_count, get()); }
  bool has_speaker_decoder() const { return detail::value(c2g2_model_has_speaker_decoder, get()) != 0; }
  double guidance_scale() const { return detail::value(c2g2_model_guidance_scale, get()); }
  int64_t parameter_count() const { return detail::value(c2g2_model_parameter_count, get()); }
  OptionLimits option_limits() const {
    OptionLimits limits;
    check(c2g2_model_option_limits(get(), &limits));
    return limits;
  }
};

class Motion : public detail::Handle<c2g2_motion, c2g2_motion_destroy> {
 public:
  using Handle::Handle;

  // `dirs`: frames × pose_dim floats.
  static Motion create(const std::string& skeleton, int32_t representation, double fps, int64_t frames,
                       const std::vector<float>& dirs) {
    return detail::make<Motion>(c2g2_motion_create, skeleton.c_str(), representation, fps, frames, dirs.data(),
                                dirs.size());
  }
  static Motion read_file(const std::string& path) {
    return detail::make<Motion>(c2g2_motion_read_file, path.c_str());
  }
  static Motion decode(const void* data, size_t size, int32_t format) {
    return detail::make<Motion>(c2g2_motion_decode, data, size, format);
  }

  void write_file(const std::string& path, bool include_joints = false) const {
    check(c2g2_motion_write_file(get(), path.c_str(), include_joints ? 1 : 0));
  }
  std::vector<uint8_t> encode(int32_t format) const {
    return detail::query_then_fill<uint8_t>([&](uint8_t* dst, size_t capacity, size_t* written) {
      return c2g2_motion_encode(get(), format, dst, capacity, written);
    });
  }

  int64_t frame_count() const { return detail::value(c2g2_motion_frame_count, get()); }
  double fps() const { return detail::value(c2g2_motion_fps, get()); }
  int32_t bone_count() const { return detail::value(c2g2_motion_bone_count, get()); }
  int32_t joint_count() const { return detail::value(c2g2_motion_joint_count, get()); }
  int32_t representation() const { return detail::value(c2g2_motion_representation, get()); }
  std::string skeleton() const { return detail::text(detail::value(c2g2_motion_skeleton, get())); }
  std::vector<float> dirs() const { return array<float>(c2g2_motion_copy_dirs); }
  std::vector<float> joint_positions() const { return array<float>(c2g2_motion_copy_joint_positions); }
  std::vector<int32_t> joint_parents() const { return array<int32_t>(c2g2_motion_joint_parents); }
  std::string provenance(const std::string& key) const {
    const char* out = nullptr;
    check(c2g2_motion_provenance(get(), key.c_str(), &out));
    return detail::text(out);
  }

 private:
  template <typename T>
  std::vector<T> array(c2g2_status (*copy)(const c2g2_motion*, T*, size_t, size_t*)) const {
    return detail::query_then_fill<T>(
        [&](T* dst, size_t capacity, size_t* written) { return copy(get(), dst, capacity, written); });
  }
};

// What a run makes: the unit motion, and the real-length one when the
// session has a speaker reference (empty otherwise).
struct Take {
  Motion unit;
  Motion real;
};

class Session {
 public:
  // (done, total) once per sampler step; return true to cancel the run. An
  // exception it throws cancels the run and is rethrown by that run.
  using Progress = std::function<bool(int64_t done, int64_t total)>;

  Session() = default;
  explicit Session(const Model& model) {
    c2g2_session* session = nullptr;
    check(c2g2_session_create(model.get(), &session));
    session_.reset(session);
  }

  // Sticky options, used by the runs that take no RunOptions.
  void set_sampler(int32_t sampler) { check(c2g2_session_set_sampler(get(), sampler)); }
  void set_steps(int64_t steps) { check(c2g2_session_set_steps(get(), steps)); }
  void set_ddim_eta(double eta) { check(c2g2_session_set_ddim_eta(get(), eta)); }
  void set_guidance_scale(double scale) { check(c2g2_session_set_guidance_scale(get(), scale)); }
  void set_seed(uint64_t seed) { check(c2g2_session_set_seed(get(), seed)); }
  void set_as_run(bool as_run) { check(c2g2_session_set_as_run(get(), as_run ? 1 : 0)); }
  void set_threads(int32_t threads) { check(c2g2_session_set_threads(get(), threads)); }
  void set_fast_kernels(bool enabled) { check(c2g2_session_set_fast_kernels(get(), enabled ? 1 : 0)); }
  void set_pin_radius(int64_t frames) { check(c2g2_session_set_pin_radius(get(), frames)); }

  // Empty `dirs`: the dataset mean pose.
  void set_seed_poses(const std::vector<float>& dirs) {
    check(c2g2_session_set_seed_poses(get(), dirs.empty() ? nullptr : dirs.data(), dirs.size()));
  }
  void set_seed_poses(const Motion& motion) { check(c2g2_session_set_seed_poses_from_motion(get(), motion.get())); }
  // Empty `bone_vectors`: real-length output off.
  void set_reference(const std::vector<float>& bone_vectors) {
    check(c2g2_session_set_reference(get(), bone_vectors.empty() ? nullptr : bone_vectors.data(),
                                     bone_vectors.size()));
  }
  void set_reference(const Motion& motion, int64_t frame) {
    check(c2g2_session_set_reference_from_motion(get(), motion.get(), frame));
  }
  void set_reference_file(const std::string& path, int64_t frame = 0) {
    check(c2g2_session_set_reference_file(get(), path.c_str(), frame));
  }

  // An empty function removes the callback.
  void set_progress(Progress progress) {
    if (!progress) {
      check(c2g2_session_set_progress_callback(get(), nullptr, nullptr));
      progress_.reset();
      return;
    }
    // On the heap, so the pointer the library holds survives moves of the Session.
    auto state = std::make_unique<ProgressState>();
    state->progress = std::move(progress);
    check(c2g2_session_set_progress_callback(get(), &Session::on_progress, state.get()));
    progress_ = std::move(state);
  }

  void set_speech_file(const std::string& path) { check(c2g2_session_set_speech_file(get(), path.c_str())); }
  void set_speech_encoded(const void* data, size_t size) {
    check(c2g2_session_set_speech_encoded(get(), data, size));
  }
  // `interleaved`: frames × channels samples in [-1, 1].
  void set_speech_samples(const std::vector<float>& interleaved, int32_t channels, int32_t sample_rate) {
    const int64_t frames = channels > 0 ? int64_t(interleaved.size()) / channels : 0;
    check(c2g2_session_set_speech_samples(get(), interleaved.data(), frames, channels, sample_rate));
  }
  int64_t speech_sample_count() const { return detail::value(c2g2_session_speech_sample_count, get()); }
  int64_t take_frame_count() const { return detail::value(c2g2_session_take_frame_count, get()); }
  std::vector<float> speech() const {
    return detail::query_then_fill<float>([&](float* dst, size_t capacity, size_t* written) {
      return c2g2_session_copy_speech(get(), dst, capacity, written);
    });
  }

  // With the sticky options, or with `options` for this run only.
  Take generate() { return run(nullptr, nullptr, 0, 0); }
  Take generate(const c2g2_run_options& options) { return run(&options, nullptr, 0, 0); }
  // Frames [begin, end) of `keep` regenerated.
  Take inbetween(const Motion& keep, int64_t begin, int64_t end) { return run(nullptr, &keep, begin, end); }
  Take inbetween(const c2g2_run_options& options, const Motion& keep, int64_t begin, int64_t end) {
    return run(&options, &keep, begin, end);
  }
  // Stops the run in flight; callable from any thread while the session exists.
  void cancel() { check(c2g2_session_cancel(get())); }

  void set_pin(int64_t frame, const std::vector<float>& dirs) {
    check(c2g2_session_set_pin(get(), frame, dirs.data(), dirs.size()));
  }
  void set_pin(int64_t frame, const Motion& motion, int64_t motion_frame) {
    check(c2g2_session_set_pin_from_motion(get(), frame, motion.get(), motion_frame));
  }
  void remove_pin(int64_t frame) { check(c2g2_session_remove_pin(get(), frame)); }
  void clear_pins() { check(c2g2_session_clear_pins(get())); }
  std::vector<int64_t> pin_frames() const {
    return detail::query_then_fill<int64_t>([&](int64_t* dst, size_t capacity, size_t* written) {
      return c2g2_session_pin_frames(get(), dst, capacity, written);
    });
  }

  c2g2_session* get() const noexcept { return session_.get(); }
  explicit operator bool() const noexcept { return bool(session_); }

 private:
  struct ProgressState {
    Progress progress;
    std::exception_ptr error;  // what the callback threw during the current run
  };

  static int32_t on_progress(int64_t done, int64_t total, void* user_data) noexcept {
    auto* state = static_cast<ProgressState*>(user_data);
    try {
      return state->progress(done, total) ? 1 : 0;
    } catch (...) {
      // Nothing may unwind through the C library: keep it and stop the run.
      state->error = std::current_exception();
      return 1;
    }
  }

  Take run(const c2g2_run_options* options, const Motion* keep, int64_t begin, int64_t end) {
    c2g2_motion* unit = nullptr;
    c2g2_motion* real = nullptr;
    const c2g2_status status =
        keep ? c2g2_session_inbetween_with_options(get(), options, keep->get(), begin, end, &unit, &real)
             : c2g2_session_generate_with_options(get(), options, &unit, &real);
    Take take{Motion(unit), Motion(real)};
    if (progress_ && progress_->error) std::rethrow_exception(std::exchange(progress_->error, nullptr));
    check(status);
    return take;
  }

  // Declared first, destroyed last: the session never outlives its callback's state.
  std::unique_ptr<ProgressState> progress_;
  detail::Owner<c2g2_session, c2g2_session_destroy> session_;
};

}  // namespace cxx
}  // namespace c2g2

#endif  // C2G2_C2G2_HPP
