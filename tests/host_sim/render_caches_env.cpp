// The test programs draw pictures in-process, as host_sim does: at the end they free cairo's
// and fontconfig's caches the same way its main() does, so the sanitizer build's leak check
// needs no suppression for those libraries.
#include <gtest/gtest.h>

#include "host_sim/render.hpp"

namespace {
class ReleaseRenderCaches final : public testing::Environment {
 public:
  void TearDown() override { teleop::host_sim::release_render_caches(); }
};

// gtest owns the environment and runs its TearDown after the last test.
[[maybe_unused]] testing::Environment* const kReleaseRenderCaches =
    testing::AddGlobalTestEnvironment(new ReleaseRenderCaches);
}  // namespace
