// Runs every scene of testdata/scenes on the reference interpreter in every profile it lists
// and checks all of its expectations. The expected pixels in those files are derived by hand
// from the specification (each entry's "comment" shows the derivation).
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <string>
#include <vector>

#include "runtime/scene/image_io.h"
#include "runtime/scene/scene_loader.h"
#include "tests/support/status.h"

namespace ps1x::scene {
namespace {

std::vector<std::string> CorpusFiles() {
  std::vector<std::string> files;
  std::filesystem::path dir = std::filesystem::path(PS1X_SOURCE_DIR) / "testdata" / "scenes";
  std::error_code ec;
  for (const auto& e : std::filesystem::directory_iterator(dir, ec))
    if (e.path().extension() == ".json") files.push_back(e.path().string());
  std::sort(files.begin(), files.end());
  return files;
}

// Checks one scene in every profile it lists.
void CheckScene(const std::string& path) {
  SCOPED_TRACE(path);
  LoadOptions options;
  options.read_image = &ReadImage;
  LoadResult r = LoadScene(path, options);
  ASSERT_TRUE(r.scene) << r.messages;
  // Corpus scenes supply exactly what their shader reads; the only warnings allowed are the
  // ones a shader draws on purpose for a spelling it shows (W1027, a def without ',').
  size_t spelling = 0;
  for (size_t at = r.messages.find("[W1027]"); at != std::string::npos;
       at = r.messages.find("[W1027]", at + 1))
    ++spelling;
  EXPECT_EQ(r.warnings, spelling) << r.messages;
  const LoadedScene& s = *r.scene;
  ASSERT_FALSE(s.scene.expect.empty()) << "a corpus scene must check something";
  ASSERT_FALSE(s.scene.precisions.empty()) << "a corpus scene lists its profiles";
  for (const std::string& name : ScenePrecisions(s.scene)) {
    auto model = ResolveNumericModel(name, s.program.version.code());
    ASSERT_TRUE(model) << model.error().message;
    interp::Output out;
    ASSERT_EQ(test::ErrorOf(RenderReference(s, *model, &out)), "");
    std::string profile = Describe(*model);
    int applied = 0;
    const std::vector<uint8_t>* covered = s.covered.empty() ? nullptr : &s.covered;
    for (const ProbeResult& p : CheckExpectations(s.scene, out, profile, covered)) {
      if (!p.applies) continue;
      ++applied;
      for (const std::string& f : p.failures)
        ADD_FAILURE() << profile << ": " << f
                      << (p.expect->comment.empty() ? "" : "\n  derivation: ") << p.expect->comment;
    }
    EXPECT_GT(applied, 0) << profile << ": no expectation applies";
  }
}

// One test for the whole corpus (one process: the image reader loads OpenImageIO); a
// failure names the scene file.
TEST(SceneCorpusTest, AllExpectationsHold) {
  std::vector<std::string> files = CorpusFiles();
  for (const std::string& f : files) CheckScene(f);
}

TEST(SceneCorpusInventoryTest, CorpusIsPresent) {
  EXPECT_GE(CorpusFiles().size(), 100u);
}

}  // namespace
}  // namespace ps1x::scene
