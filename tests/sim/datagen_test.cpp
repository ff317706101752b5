// Data generation: rendered samples are deterministic whatever was rendered before, the mask
// marks where the glass changes the image, and the writer keeps every finished image through
// failures and interruptions (a resumed run ends with exactly the files of an uninterrupted one).
#include "glassbot/sim/datagen.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <sstream>

#include "../file_tree.hpp"
#include "../scenes/temp_dir.hpp"
#include "glassbot/error.hpp"
#include "glassbot/file_io.hpp"

namespace glassbot::sim {
namespace {

namespace fs = std::filesystem;
using scenes::testing::TempDir;
using ::testing::HasSubstr;

// Small views on the office layout with near panes and bottles, some negatives.
constexpr const char* kSpec = R"(image: {width: 160, height: 120}
bases: [scenes/datagen/layouts/office.yaml]
floor: {textures: [tiles, carpet], variants: 2}
walls: {textures: [none, wood], variants: 2}
glass:
  p_none: 0.2
  count: [1, 2]
  shapes: {pane: 2, bottle: 1}
  distance: [1.0, 2.5]
  lateral: [-0.4, 0.4]
  bottle: {mesh: scenes/meshes/bottle.obj}
distractors: {count: [0, 2]}
lights: {directional: [0, 1], point: [1, 2]}
sensor: {noise: [0, 2], p_jpeg: 0.3}
)";

const scenes::DatagenSpec& Spec() {
  static const scenes::DatagenSpec spec = scenes::ParseDatagenSpec(kSpec, "spec.yaml");
  return spec;
}

DatagenOptions Options(int count, int jobs = 1) {
  DatagenOptions o;
  o.count = count;
  o.seed = 5;
  o.jobs = jobs;
  o.progress_interval_s = 0.0;
  return o;
}

DatagenReport Generate(const fs::path& dir, const DatagenOptions& options, std::ostream& log) {
  return RunDatagen(Spec(), dir.string(), options, log);
}

TEST(DatagenTest, ASampleRendersTheSameFreshOrAfterOtherScenes) {
  DatagenRenderer fresh, used;
  for (int i = 0; i < 4; ++i) used.Render(scenes::SampleDatagen(Spec(), 5, i));
  const DatagenFiles a = fresh.Render(scenes::SampleDatagen(Spec(), 5, 6));
  const DatagenFiles b = used.Render(scenes::SampleDatagen(Spec(), 5, 6));
  EXPECT_EQ(a.image, b.image);
  EXPECT_EQ(a.mask, b.mask);
  EXPECT_EQ(a.depth, b.depth);
  EXPECT_EQ(a.meta_line, b.meta_line);
  EXPECT_NE(fresh.Render(scenes::SampleDatagen(Spec(), 5, 7)).image, a.image);
}

TEST(DatagenTest, TheMaskCoversThePixelsTheGlassChanges) {
  DatagenRenderer renderer;
  int checked = 0;
  for (int i = 0; i < 12 && checked < 4; ++i) {
    const scenes::DatagenSample sample = scenes::SampleDatagen(Spec(), 5, i);
    if (sample.glass_objects.empty()) continue;
    renderer.Render(sample);
    const cv::Mat with = renderer.last_bgr().clone(), mask = renderer.last_mask().clone();
    const double share = cv::countNonZero(mask) / static_cast<double>(mask.total());
    if (share < 0.01) continue;  // glass mostly hidden behind something
    EXPECT_LT(share, 0.9) << i;
    // the same view with the glass made fully clear-through and unlit: the pixels that change
    // are the mask's
    scenes::DatagenSample clear = sample;
    clear.sensor = {};
    for (int g : clear.glass_objects) clear.scene.objects[g].pose.xyz.z() -= 100.0;
    scenes::DatagenSample clean = sample;
    clean.sensor = {};
    renderer.Render(clean);
    const cv::Mat glass = renderer.last_bgr().clone();
    renderer.Render(clear);
    const cv::Mat without = renderer.last_bgr().clone();
    cv::Mat diff;
    cv::absdiff(glass, without, diff);
    cv::cvtColor(diff, diff, cv::COLOR_BGR2GRAY);
    cv::Mat outside;
    cv::bitwise_not(mask, outside);
    EXPECT_GT(cv::mean(diff, mask)[0], 2.0) << i;
    EXPECT_LT(cv::mean(diff, outside)[0], 0.5 * cv::mean(diff, mask)[0]) << i;
    ++checked;
  }
  EXPECT_GE(checked, 2);
}

TEST(DatagenTest, WritesTheLayoutAndOneMetaLinePerImageInIndexOrder) {
  TempDir dir;
  std::ostringstream log;
  const DatagenReport report = Generate(dir.path() / "set", Options(6, 2), log);
  EXPECT_EQ(report.written, 6);
  EXPECT_TRUE(report.failed.empty());
  EXPECT_THAT(log.str(), HasSubstr("6/6 images (100%)"));
  EXPECT_THAT(log.str(), HasSubstr("images/s, ETA"));
  for (const char* sub : {"images", "masks", "labels", "depth"})
    for (int i = 0; i < 6; ++i) {
      char name[32];
      std::snprintf(name, sizeof(name), "/%06d.png", i);
      const cv::Mat m =
          cv::imread((dir.path() / "set").string() + "/" + sub + name, cv::IMREAD_UNCHANGED);
      ASSERT_FALSE(m.empty()) << sub << name;
      EXPECT_EQ(m.cols, 160);
      EXPECT_EQ(m.depth(), std::string(sub) == "depth" ? CV_16U : CV_8U);
    }
  std::ifstream meta(dir.path() / "set" / "meta.jsonl");
  std::string line;
  int n = 0;
  while (std::getline(meta, line)) {
    EXPECT_THAT(line, HasSubstr("\"index\":" + std::to_string(n) + ","));
    EXPECT_THAT(line, HasSubstr("\"family\":"));
    EXPECT_THAT(line, HasSubstr("\"floor_texture\":"));
    ++n;
  }
  EXPECT_EQ(n, 6);
  // a second run into the same folder must be asked for
  EXPECT_THROW(Generate(dir.path() / "set", Options(6), log), Error);
}

TEST(DatagenTest, AThrowingSampleIsReportedAndTheRunGoesOnAndResumeRetriesIt) {
  TempDir dir;
  std::ostringstream log;
  const auto factory = [](int bad) -> DatagenWorkerFactory {
    return [bad]() -> DatagenWorker {
      auto renderer = std::make_shared<DatagenRenderer>();
      return [renderer, bad](int index) {
        if (index == bad) throw Error("no such luck");
        return renderer->Render(scenes::SampleDatagen(Spec(), 5, index));
      };
    };
  };
  const DatagenReport first =
      WriteDatagenDataset((dir.path() / "set").string(), Options(5), "{}", factory(2), log);
  EXPECT_EQ(first.written, 4);
  EXPECT_EQ(first.failed, std::vector<int>{2});
  EXPECT_THAT(log.str(), HasSubstr("sample 2 failed: no such luck"));
  EXPECT_FALSE(fs::exists(dir.path() / "set" / "images" / "000002.png"));
  DatagenOptions resume = Options(5);
  resume.resume = true;
  const DatagenReport second =
      WriteDatagenDataset((dir.path() / "set").string(), resume, "{}", factory(-1), log);
  EXPECT_EQ(second.already_done, 4);
  EXPECT_EQ(second.written, 1);
  EXPECT_TRUE(fs::exists(dir.path() / "set" / "images" / "000002.png"));
}

TEST(DatagenTest, ResumingAnInterruptedRunGivesExactlyTheFilesOfAnUninterruptedOne) {
  TempDir dir;
  std::ostringstream log;
  Generate(dir.path() / "whole", Options(8, 2), log);
  // an interrupted run: what a kill can leave behind
  Generate(dir.path() / "cut", Options(8, 1), log);
  const fs::path cut = dir.path() / "cut";
  fs::remove(cut / "images" / "000003.png");                   // files of an image half written
  WriteFileAtomically(cut / "masks" / "000006.png.tmp", "x");  // a temporary never renamed
  std::string meta = ReadFile(cut / "meta.jsonl");
  const std::size_t last = meta.rfind('\n', meta.size() - 2);
  meta = meta.substr(0, last + 20);  // the last line torn in the middle
  WriteFileAtomically(cut / "meta.jsonl", meta);
  DatagenOptions resume = Options(8, 2);
  resume.resume = true;
  const DatagenReport report = Generate(cut, resume, log);
  EXPECT_EQ(report.already_done, 6);
  EXPECT_EQ(report.written, 2);
  EXPECT_EQ(glassbot::testing::FileTree(cut), glassbot::testing::FileTree(dir.path() / "whole"));
  // another seed is refused
  resume.seed = 6;
  EXPECT_THROW(Generate(cut, resume, log), Error);
}

TEST(DatagenTest, OptionsAreValidatedByName) {
  DatagenOptions o;
  o.jobs = 0;
  EXPECT_THROW(o.Validate(), Error);
  o = {};
  o.count = 0;
  EXPECT_THROW(o.Validate(), Error);
  o = {};
  o.png_compression = -2;
  try {
    o.Validate();
    FAIL();
  } catch (const Error& e) {
    EXPECT_THAT(e.what(), HasSubstr("png_compression"));
  }
}

}  // namespace
}  // namespace glassbot::sim
