// Fuzz harness: a reward-model file (detector::RewardModel::Parse); a model that parses must
// write itself back unchanged (Parse(ToJson()) gives the same JSON).
#include "fuzz_target.hpp"
#include "glassbot/detector/reward_model.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  return glassbot::fuzz::Run([&] {
    using glassbot::detector::RewardModel;
    const RewardModel model =
        RewardModel::Parse(std::string(glassbot::fuzz::AsText(data, size)), "fuzz_model.json");
    const std::string json = model.ToJson();
    if (RewardModel::Parse(json, "fuzz_model_again.json").ToJson() != json) {
      std::fprintf(stderr, "fuzz: the model does not read back as it was written\n");
      std::abort();
    }
  });
}
