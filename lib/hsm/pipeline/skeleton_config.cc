#include "hsm/pipeline/skeleton_config.h"

#include <cmath>

#include "hsm/core/error.h"

namespace hsm::pipeline {

void ClassifyOptions::Check() const {
  HSM_CHECK(std::isfinite(window_s) && window_s >= 0, ConfigError,
            "classify.window_s must be >= 0 (got ", window_s, ")");
  HSM_CHECK(std::isfinite(every_s) && every_s >= 0, ConfigError,
            "classify.every_s must be >= 0 (got ", every_s, ")");
  HSM_CHECK(!source.empty(), ConfigError, "classify.source must not be empty");
  HSM_CHECK(system == "posture" || system == "joint", ConfigError,
            "classify.system must be posture or joint (got '", system, "')");
}

Json ClassifyOptions::ToJson() const {
  return Json{{"window_s", window_s}, {"every_s", every_s}, {"source", source}, {"system", system}};
}

SkeletonConfig ReadSkeletonConfig(const Config& c) {
  SkeletonConfig s;
  s.features = perception::ReadSkeletonFeatureOptions(c.Child("skeleton_features"));
  s.train = learn::ReadSkeletonTrainOptions(c.Child("skeleton_train"));
  const Config k = c.Child("classify");
  k.Get("window_s", &s.classify.window_s);
  k.Get("every_s", &s.classify.every_s);
  k.Get("source", &s.classify.source);
  k.Get("system", &s.classify.system);
  s.classify.Check();
  return s;
}

}  // namespace hsm::pipeline
