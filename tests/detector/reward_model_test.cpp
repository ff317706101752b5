#include "glassbot/detector/reward_model.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>

#include <nlohmann/json.hpp>

#include "glassbot/error.hpp"

namespace glassbot::detector {
namespace {

std::string ErrorOf(const std::string& json_text) {
  try {
    RewardModel::Parse(json_text, "model.json");
  } catch (const Error& e) {
    return e.what();
  }
  return "";
}

nlohmann::json ValidJson() { return nlohmann::json::parse(RewardModel().ToJson()); }

TEST(RewardModelTest, SavesAndLoadsEveryField) {
  RewardModel model;
  model.cr.values[3] = 0.8;
  model.hand_set.ncc_low = -0.3;
  model.ensemble.weights[4] = 2.5;
  model.ensemble.threshold = 0.61;
  model.provenance.command = "glassbot train x";
  const std::string path = (std::filesystem::temp_directory_path() / "glassbot_model_test.json").string();
  model.Save(path);
  const RewardModel loaded = RewardModel::Load(path);
  EXPECT_EQ(loaded.ToJson(), model.ToJson());
  std::filesystem::remove(path);
}

TEST(RewardModelTest, SavesAndLoadsABoostedEnsemble) {
  RewardModel model;
  model.ensemble.kind = Ensemble::Kind::kBoosted;
  model.ensemble.stumps = {{Feature::kSaturation, 0.42, -0.3, 0.8}, {Feature::kCrossCorrelation, 0.1, 0.2, -0.1}};
  model.ensemble.threshold = 0.3;
  const RewardModel loaded = RewardModel::Parse(model.ToJson(), "boosted.json");
  EXPECT_EQ(loaded.ToJson(), model.ToJson());
  std::array<double, kFeatureCount> rewards{};
  rewards[static_cast<int>(Feature::kSaturation)] = 0.5;  // above 0.42: +0.8
  rewards[static_cast<int>(Feature::kCrossCorrelation)] = 0.0;  // at most 0.1: +0.2
  EXPECT_NEAR(loaded.ensemble.Score(rewards), 1.0 / (1.0 + std::exp(-2.0 * (0.8 + 0.2))), 1e-12);

  nlohmann::json json = nlohmann::json::parse(model.ToJson());
  json["ensemble"]["stumps"][1]["cue"] = "colour";
  EXPECT_NE(ErrorOf(json.dump()).find("'ensemble.stumps[1].cue' value 'colour' is not a cue"), std::string::npos)
      << ErrorOf(json.dump());
  json = nlohmann::json::parse(model.ToJson());
  json["ensemble"]["stumps"] = nlohmann::json::array();
  EXPECT_NE(ErrorOf(json.dump()).find("'ensemble.stumps' has 0 entries"), std::string::npos);
  json = nlohmann::json::parse(model.ToJson());
  json["ensemble"]["kind"] = "forest";
  EXPECT_NE(ErrorOf(json.dump()).find("'ensemble.kind' value 'forest' is not 'logistic' or 'boosted'"),
            std::string::npos);
  // a model written before boosting existed has no kind: logistic
  json = ValidJson();
  json["ensemble"].erase("kind");
  EXPECT_EQ(RewardModel::Parse(json.dump(), "old.json").ensemble.kind, Ensemble::Kind::kLogistic);
}

TEST(RewardModelTest, ShippedDefaultModelLoads) { EXPECT_NO_THROW(RewardModel::Load(DefaultModelPath())); }

TEST(RewardModelTest, ErrorsNameFileKeyAndValue) {
  EXPECT_NE(ErrorOf("{not json").find("model.json: not valid JSON"), std::string::npos);
  // found by fuzzing (tests/data/fuzz/reward_model/number_beyond_double.json): a number beyond
  // double is nlohmann's out_of_range, which escaped as an internal error
  EXPECT_NE(ErrorOf("{\"version\": 2e999}").find("model.json: not valid JSON (" ), std::string::npos)
      << ErrorOf("{\"version\": 2e999}");

  nlohmann::json json = ValidJson();
  json["version"] = 7;
  EXPECT_NE(ErrorOf(json.dump()).find("'version' value 7"), std::string::npos) << ErrorOf(json.dump());

  json = ValidJson();
  json["tables"].erase("cb");
  EXPECT_NE(ErrorOf(json.dump()).find("'tables.cb' is missing"), std::string::npos);

  json = ValidJson();
  json["tables"]["cr"]["values"][2] = 1.5;
  EXPECT_NE(ErrorOf(json.dump()).find("'tables.cr.values[2]' value 1.5 is outside [0, 1]"), std::string::npos)
      << ErrorOf(json.dump());

  json = ValidJson();
  json["tables"]["saturation"]["values"] = nlohmann::json::array();
  EXPECT_NE(ErrorOf(json.dump()).find("'tables.saturation.values' has 0 entries"), std::string::npos);

  json = ValidJson();
  json["ensemble"]["threshold"] = "high";
  EXPECT_NE(ErrorOf(json.dump()).find("'ensemble.threshold' value \"high\" is not a number"), std::string::npos);

  json = ValidJson();
  json["hand_set"]["ncc_low"] = 0.9;
  json["hand_set"]["ncc_high"] = 0.1;
  EXPECT_NE(ErrorOf(json.dump()).find("ncc_high"), std::string::npos);
}

TEST(RewardModelTest, MissingFileNamesThePath) {
  try {
    RewardModel::Load("/nonexistent/model.json");
    FAIL();
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent/model.json"), std::string::npos);
  }
}

TEST(RewardTableTest, ClampsToTheEndBins) {
  const RewardTable table{0.0, 4.0, {0.1, 0.2, 0.3, 0.4}};
  EXPECT_DOUBLE_EQ(table(-1.0), 0.1);
  EXPECT_DOUBLE_EQ(table(1.5), 0.2);
  EXPECT_DOUBLE_EQ(table(3.99), 0.4);
  EXPECT_DOUBLE_EQ(table(100.0), 0.4);
  // bin edges belong to the bin above them; NaN and a value below lo by less than a bin take
  // the first bin
  EXPECT_DOUBLE_EQ(table(1.0), 0.2);
  EXPECT_DOUBLE_EQ(table(3.0), 0.4);
  EXPECT_DOUBLE_EQ(table(-0.5), 0.1);
  EXPECT_DOUBLE_EQ(table(std::nan("")), 0.1);
  EXPECT_THROW(RewardTable{}(0.5), Error);
}

}  // namespace
}  // namespace glassbot::detector
