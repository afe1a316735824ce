// The orbit camera: where it looks from, and that framing keeps a box in view.
#include <gtest/gtest.h>

#include <glm/geometric.hpp>
#include <glm/vec4.hpp>

#include "render/orbit_camera.h"

namespace c2g2::viewer {
namespace {

Bounds box(glm::vec3 min, glm::vec3 max) {
  Bounds bounds;
  bounds.extend(min);
  bounds.extend(max);
  return bounds;
}

// Every corner of `bounds` inside the clip volume of `camera` at `aspect`.
void expect_in_view(const OrbitCamera& camera, const Bounds& bounds, float aspect) {
  const glm::mat4 view_projection = camera.projection(aspect) * camera.view();
  for (int corner = 0; corner < 8; ++corner) {
    const glm::vec3 p((corner & 1) ? bounds.max.x : bounds.min.x, (corner & 2) ? bounds.max.y : bounds.min.y,
                      (corner & 4) ? bounds.max.z : bounds.min.z);
    const glm::vec4 clip = view_projection * glm::vec4(p, 1.0f);
    ASSERT_GT(clip.w, 0.0f);
    EXPECT_LE(std::abs(clip.x / clip.w), 1.0f) << "corner " << corner;
    EXPECT_LE(std::abs(clip.y / clip.w), 1.0f) << "corner " << corner;
    EXPECT_LE(std::abs(clip.z / clip.w), 1.0f) << "corner " << corner;
  }
}

TEST(OrbitCamera, YawZeroLooksAtTheFrontFromPlusZ) {
  OrbitCamera camera;
  camera.pitch_degrees = 0.0f;
  camera.distance = 2.0f;
  camera.target = glm::vec3(0.0f, 1.0f, 0.0f);
  const glm::vec3 eye = camera.eye();
  EXPECT_NEAR(eye.x, 0.0f, 1e-5f);
  EXPECT_NEAR(eye.y, 1.0f, 1e-5f);
  EXPECT_NEAR(eye.z, 2.0f, 1e-5f);
  camera.yaw_degrees = 90.0f;  // the character's left, +x
  EXPECT_NEAR(camera.eye().x, 2.0f, 1e-5f);
  camera.yaw_degrees = 0.0f;
  camera.pitch_degrees = 30.0f;  // from above
  EXPECT_GT(camera.eye().y, 1.9f);
}

TEST(OrbitCamera, FramingKeepsTheWholeBoxInView) {
  const Bounds character = box({-0.9f, 0.0f, -0.2f}, {0.9f, 1.75f, 0.2f});
  for (float aspect : {1.0f, 0.5f, 2.0f}) {
    for (float yaw : {0.0f, 35.0f, 180.0f}) {
      OrbitCamera camera;
      camera.yaw_degrees = yaw;
      camera.frame(character, aspect);
      EXPECT_NEAR(camera.target.y, 0.875f, 1e-5f);
      expect_in_view(camera, character, aspect);
    }
  }
}

TEST(OrbitCamera, EmptyBoundsChangeNothing) {
  OrbitCamera camera;
  camera.distance = 7.0f;
  camera.frame(Bounds(), 1.0f);
  EXPECT_EQ(camera.distance, 7.0f);
}

TEST(OrbitCamera, ControlsStayWithinLimits) {
  OrbitCamera camera;
  camera.orbit(0.0f, 500.0f);
  EXPECT_EQ(camera.pitch_degrees, OrbitCamera::kMaxPitchDegrees);
  camera.orbit(370.0f, -1000.0f);
  EXPECT_EQ(camera.pitch_degrees, -OrbitCamera::kMaxPitchDegrees);
  EXPECT_NEAR(camera.yaw_degrees, 10.0f, 1e-4f);
  const float distance = camera.distance;
  camera.zoom(0.0f);
  camera.zoom(-1.0f);
  camera.zoom(std::numeric_limits<float>::quiet_NaN());
  EXPECT_EQ(camera.distance, distance);
  camera.zoom(1e-9f);
  EXPECT_EQ(camera.distance, OrbitCamera::kMinDistance);
  camera.zoom(1e30f);
  EXPECT_EQ(camera.distance, OrbitCamera::kMaxDistance);
}

TEST(OrbitCamera, PanMovesTheTargetAcrossTheView) {
  OrbitCamera camera;
  camera.pitch_degrees = 0.0f;
  camera.distance = 2.0f;
  camera.target = glm::vec3(0.0f);
  camera.pan(0.5f, 0.25f);  // seen from +z, right is +x
  EXPECT_NEAR(camera.target.x, 1.0f, 1e-5f);
  EXPECT_NEAR(camera.target.y, 0.5f, 1e-5f);
  EXPECT_NEAR(camera.target.z, 0.0f, 1e-5f);
}

}  // namespace
}  // namespace c2g2::viewer
