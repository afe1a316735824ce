// Runs the Khronos glTF-Validator (npm package gltf-validator, installed into
// tools/node_modules by tools/setup.sh) through node on one file.
#pragma once

#include <nlohmann/json.hpp>
#include <optional>
#include <string>

namespace c2g2::test {

// Why the validator cannot run here (no node, package not installed), or
// nothing when it can.
std::optional<std::string> gltf_validator_missing();
// The validator's JSON report; fails the test (ADD_FAILURE) and returns null
// when it does not run.
nlohmann::json gltf_validator_report(const std::string& file);

}  // namespace c2g2::test

#define C2G2_GLTF_VALIDATOR_OR_SKIP()                                                            \
  if (auto why = ::c2g2::test::gltf_validator_missing()) GTEST_SKIP() << *why
