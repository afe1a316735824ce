#include "motion/skeleton.h"

#include "core/error.h"
#include "motion/skeleton_tables.h"

namespace c2g2 {

int SkeletonSpec::joint_index(const std::string& joint_name) const {
  for (int i = 0; i < joint_count(); ++i)
    if (joint_names[static_cast<size_t>(i)] == joint_name) return i;
  fail(ErrorCode::kInvalidArgument, "skeleton " + name + " has no joint named '" + joint_name + "'");
}

const SkeletonSpec& skeleton_spec(SkeletonKind kind) {
  static const SkeletonSpec ted_gesture = detail::make_ted_gesture_spec();
  static const SkeletonSpec ted_expressive = detail::make_ted_expressive_spec();
  switch (kind) {
    case SkeletonKind::kTedGesture:
      return ted_gesture;
    case SkeletonKind::kTedExpressive:
      return ted_expressive;
  }
  fail(ErrorCode::kInternal, "skeleton_spec: invalid SkeletonKind " + std::to_string(static_cast<int>(kind)));
}

std::optional<SkeletonKind> find_skeleton_kind(const std::string& name) {
  for (SkeletonKind kind : {SkeletonKind::kTedGesture, SkeletonKind::kTedExpressive})
    if (skeleton_spec(kind).name == name) return kind;
  return std::nullopt;
}

SkeletonKind skeleton_kind_from_name(const std::string& name) {
  if (auto kind = find_skeleton_kind(name)) return *kind;
  fail(ErrorCode::kInvalidArgument, "unknown skeleton '" + name + "' (known: " + known_skeleton_names() + ")");
}

std::string known_skeleton_names() {
  return skeleton_spec(SkeletonKind::kTedGesture).name + ", " + skeleton_spec(SkeletonKind::kTedExpressive).name;
}

}  // namespace c2g2
