// The mapping config (mapping/mapping_options.h, strict keys) from YAML text, and the
// options' JSON round trip that map files rely on.
#include "fuzz_util.h"
#include "hsm/core/config.h"
#include "hsm/mapping/mapping_options.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  hsm::fuzz::Expect([&] {
    hsm::Config c = hsm::Config::Parse(text, "fuzz.yaml");
    const hsm::mapping::MappingOptions o = hsm::mapping::ReadMappingOptions(c.Child("mapping"));
    c.Finish();
    const hsm::mapping::MappingOptions back =
        hsm::mapping::MappingOptionsFromJson(o.ToJson(), "fuzz");
    if (back.ToJson() != o.ToJson()) std::abort();  // a map file would not read back its options
  });
  return 0;
}
