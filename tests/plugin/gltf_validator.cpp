#include "gltf_validator.h"

#include <gtest/gtest.h>

#include <filesystem>

#include "run_command.h"

namespace c2g2::test {

std::optional<std::string> gltf_validator_missing() {
  if (!std::filesystem::exists(std::string(C2G2_GLTF_VALIDATOR_DIR) + "/package.json"))
    return std::string("gltf-validator not installed in " C2G2_GLTF_VALIDATOR_DIR " (run tools/setup.sh)");
  if (run_command("node --version").exit_code != 0) return std::string("node not found (run tools/setup.sh)");
  return std::nullopt;
}

nlohmann::json gltf_validator_report(const std::string& file) {
  // The report goes to stdout; node's own errors, if any, follow it.
  const CommandRun r = run_command("node " + shell_quote(C2G2_GLTF_VALIDATOR_SCRIPT) + " " + shell_quote(C2G2_GLTF_VALIDATOR_DIR) +
                                   " " + shell_quote(file));
  if (r.exit_code != 0) {
    ADD_FAILURE() << "gltf-validator failed on " << file << ": " << r.output;
    return nullptr;
  }
  return nlohmann::json::parse(r.output);
}

}  // namespace c2g2::test
