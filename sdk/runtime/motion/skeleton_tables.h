// Builders of the constant skeleton tables; only skeleton.cpp calls them.
#pragma once

#include "motion/skeleton.h"

namespace c2g2::detail {

SkeletonSpec make_ted_gesture_spec();
SkeletonSpec make_ted_expressive_spec();

}  // namespace c2g2::detail
