// The figures `hsm eval compare` reads: the first byte picks a baselines file (YAML) or a figures
// file (JSON, format hsm.figures), the rest is the file; what reads is compared with itself and
// blessed back, as `hsm eval compare RUN RUN --bless` does.
#include "fuzz_util.h"
#include "hsm/eval/figures.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  if (size == 0) return 0;
  const std::string& path =
      hsm::fuzz::InputFile(data + 1, size - 1, data[0] % 2 ? ".yaml" : ".json");
  hsm::fuzz::Expect([&] {
    const hsm::eval::FigureSet set = hsm::eval::ReadFigureSet(path);
    const auto rows = hsm::eval::CompareFigureSets(set, set);
    hsm::eval::FigureComparisonToText(set, set, rows, true);
    hsm::eval::FigureComparisonToJson(set, set, rows).dump();
    hsm::eval::BaselinesYaml(set, rows);
  });
  return 0;
}
