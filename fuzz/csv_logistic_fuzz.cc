// Tables and models read from other runs: CSV tables (io/csv.h: feature tables, people.csv)
// and eq. 2.5 logistic model files (perception/evidence_model.h, hsm.logistic), the input's two
// NUL-separated parts.
#include "fuzz_util.h"
#include "hsm/core/labels.h"
#include "hsm/io/csv.h"
#include "hsm/perception/evidence_model.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const auto parts = hsm::fuzz::Parts(data, size, 2);
  const std::string& dir = hsm::fuzz::InputDir(parts, {"table.csv", "logistic.json"});
  hsm::fuzz::Expect([&] { hsm::io::ReadCsv(dir + "/table.csv"); });
  hsm::fuzz::Expect([&] {
    hsm::perception::LogisticModel::FromJsonFile(dir + "/logistic.json",
                                                 hsm::LabelSet::OfficeContexts());
  });
  return 0;
}
