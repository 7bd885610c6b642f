// Observation logs (io/observation_log.h, hsm.observations JSON Lines), over the office labels.
#include "fuzz_util.h"
#include "hsm/io/observation_log.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string& path = hsm::fuzz::InputFile(data, size, ".jsonl");
  hsm::fuzz::Expect([&] {
    hsm::io::ObservationLogReader r(path, hsm::LabelSet::OfficeContexts());
    hsm::io::Observation o;
    while (r.Next(&o)) {
    }
  });
  return 0;
}
