// The character's body as capsules, for keeping the hands out of it: the
// torso (one capsule per spine segment from the hips to the neck), the head,
// and per arm the upper arm, forearm and hand. Each capsule rides on one
// joint; its ends are fixed in that joint's frame.
//
// Radii come from the skinned mesh where there is one (the median distance
// from the segment of the vertices each capsule's joints move most, so a
// torso wider than it is deep gets a radius between the two), and from the
// skeleton's proportions otherwise (shoulder span, head and hand lengths).
#pragma once

#include <glm/gtc/quaternion.hpp>
#include <optional>
#include <vector>

#include "gltf/gltf_character.h"
#include "retarget/map_detection.h"

namespace c2g2 {

struct Capsule {
  int joint = -1;        // the joint it rides on
  glm::dvec3 a{0.0}, b{0.0};  // its segment's ends in that joint's frame
  double radius = 0.0;   // in the skeleton's world units
};

struct ArmCapsules {
  std::optional<Capsule> upper, forearm, hand;
};

struct BodyCapsules {
  std::vector<Capsule> torso;  // hips → … → neck
  std::optional<Capsule> head;
  ArmCapsules arms[2];         // left, right
  bool from_mesh = false;      // radii fitted to the skinned mesh
};

// Throws nothing: parts the map lacks are left out.
BodyCapsules fit_body_capsules(const GltfCharacter& character, const BoundRetargetMap& map);

// A capsule placed by a pose's world rotations and positions (FK).
struct PlacedCapsule {
  glm::dvec3 a{0.0}, b{0.0};
  double radius = 0.0;
};
PlacedCapsule place(const Capsule& c, const std::vector<glm::dquat>& world_rotations,
                    const std::vector<glm::dvec3>& world_positions);

// How deep two capsules overlap (0 when apart), and the unit direction that
// pushes `mover` out of `obstacle` (between their closest points).
struct Overlap {
  double depth = 0.0;
  glm::dvec3 push{0.0};
};
Overlap overlap(const PlacedCapsule& mover, const PlacedCapsule& obstacle);

}  // namespace c2g2
