// Replays every input that once made a fuzz target fail (tests/fuzz/regressions/<target>/*,
// found by tools/fuzz.sh) through the same target body in the normal build: each must now be
// read or rejected with an InputError (fuzz_targets.hpp).
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <iterator>

#include "fuzz_targets.hpp"

namespace musco::fuzz {
namespace {

namespace fs = std::filesystem;

std::vector<fs::path> regressionInputs() {
  std::vector<fs::path> inputs;
  for (const auto& entry :
       fs::recursive_directory_iterator(fs::path(MUSCO_SOURCE_DIR) / "tests/fuzz/regressions"))
    if (entry.is_regular_file()) inputs.push_back(entry.path());
  std::sort(inputs.begin(), inputs.end());
  return inputs;
}

TEST(FuzzRegressions, EveryInputIsReadOrRejectedWithAnInputError) {
  const std::vector<fs::path> inputs = regressionInputs();
  EXPECT_FALSE(inputs.empty());
  for (const fs::path& input : inputs) {
    const std::string target = input.parent_path().filename().string();
    const FuzzBody body = fuzzBody(target);
    ASSERT_NE(body, nullptr) << input << ": no fuzz target '" << target << "'";
    std::ifstream in(input, std::ios::binary);
    const std::string bytes((std::istreambuf_iterator<char>(in)), {});
    EXPECT_NO_THROW(body(reinterpret_cast<const uint8_t*>(bytes.data()), bytes.size())) << input;
  }
}

}  // namespace
}  // namespace musco::fuzz
