// Keeps a gesture's intent on a character whose proportions differ from the
// generated skeleton's (short arms, the usual game character): copying bone
// directions puts a short arm's hand higher and nearer the shoulder than the
// gesture's. The fit places each hand where the source's wrist is relative to
// its own shoulder, in shoulder widths, scaled by the character's shoulder
// width; a target the arm cannot reach keeps its height and forward distance
// and gives up sideways reach first, then shortens along its direction. A
// two-bone solve turns the upper arm and forearm so the wrist lands there,
// keeping the elbow's bend plane from the direction-copied pose; the hand and
// fingers keep their local rotations. The targets follow the source's
// positions continuously, so the motion stays as smooth as the take's.
#pragma once

#include <map>
#include <optional>
#include <string>

#include "character/character_skeleton.h"
#include "retarget/map_detection.h"
#include "retarget/retarget_result.h"
#include "retarget/source_drivers.h"

namespace c2g2 {

enum class ProportionMode {
  kOff,   // bone directions only
  // Fit when the arm length per shoulder width is shorter than the source's by
  // more than kProportionTolerance (core/limits.h). Longer arms are left
  // alone: realistic rigs whose arm joints sit inside the shoulder read as
  // long-armed by joint spacing alone.
  kAuto,
  kOn,    // always fit
};
// "off", "auto", "on": what the CLI and the bindings take.
const std::map<std::string, ProportionMode>& proportion_mode_names();
const char* proportion_mode_name(ProportionMode mode);

// The character's arm length (upper arm + forearm, both sides' mean) per
// shoulder width (between the upper-arm joints), in its rest pose; nullopt
// when the map lacks an arm or the shoulders coincide.
std::optional<double> character_arm_per_shoulder_width(const CharacterSkeleton& skeleton, const BoundRetargetMap& map);

// Fits the arms of `result` (direction-copied, before layering and body
// correction) to the character's proportions, as `mode` decides; nullopt for
// kOff. Only arms whose upper arm and forearm the take animates (the mask's)
// are fitted.
std::optional<ProportionReport> fit_proportions(const SourceDrivers& source, const CharacterSkeleton& skeleton,
                                                const BoundRetargetMap& map, ProportionMode mode,
                                                RetargetResult& result);

}  // namespace c2g2
