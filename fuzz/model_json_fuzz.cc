// Model files hsm writes and reads back: the first byte picks the eq. 2.5 logistic model
// (perception/evidence_model.h, against the office contexts), the skeleton context classifier
// (learn/skeleton_classifier.h) or the HOG model (learn/hog_classifier.h); the rest is the file.
#include "fuzz_util.h"
#include "hsm/core/labels.h"
#include "hsm/learn/hog_classifier.h"
#include "hsm/learn/skeleton_classifier.h"
#include "hsm/perception/evidence_model.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  if (size == 0) return 0;
  const std::string& path = hsm::fuzz::InputFile(data + 1, size - 1, ".json");
  hsm::fuzz::Expect([&] {
    switch (data[0] % 3) {
      case 0:
        hsm::perception::LogisticModel::FromJsonFile(path, hsm::LabelSet::OfficeContexts());
        break;
      case 1:
        hsm::learn::SkeletonClassifier::FromJsonFile(path);
        break;
      default:
        hsm::learn::HogModel::FromJsonFile(path);
    }
  });
  return 0;
}
