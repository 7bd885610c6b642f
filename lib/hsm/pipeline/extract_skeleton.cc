#include "hsm/pipeline/extract_skeleton.h"

#include <chrono>

#include "hsm/core/error.h"
#include "hsm/core/file.h"
#include "hsm/core/log.h"
#include "hsm/core/progress.h"
#include "hsm/io/skeleton_reader.h"
#include "hsm/perception/feature_table.h"
#include "hsm/pipeline/skeleton_config.h"

namespace hsm::pipeline {

void RunExtractSkeleton(const ExtractSkeletonOptions& f) {
  SetQuiet(f.run.quiet);
  const auto start = std::chrono::steady_clock::now();
  const Config cfg = LoadConfig(f.run);
  SkeletonConfig sc = ReadSkeletonConfig(cfg);
  cfg.Finish();
  if (!f.up.empty()) {
    HSM_CHECK(f.up == "hint" || f.up == "legs", UsageError, "--up must be hint or legs, not '",
              f.up, "'");
    sc.features.up = f.up == "legs" ? perception::UpMode::kLegs : perception::UpMode::kHint;
  }
  const io::SkeletonFormat format = io::ParseSkeletonFormat(f.format);
  io::SkeletonReadOptions ro;
  ro.fps = f.fps;
  LogInfo("reading " + f.data + " (" + std::string(io::FormatName(format)) + ")");
  io::SkeletonDataset ds = io::LoadSkeletonDataset(f.data, format, f.labels, ro);
  for (const auto& w : ds.stats.warnings) LogWarning(w);

  perception::FeatureTable table;
  Json seqs = Json::array();
  long frames = 0, invalid = 0, sitting = 0, from_legs = 0;
  Progress progress("features", static_cast<long long>(ds.sequences.size()));
  for (size_t i = 0; i < ds.sequences.size(); ++i) {
    const geometry::SkeletonSequence& s = ds.sequences[i];
    const perception::UpEstimate up = perception::EstimateUp(s, sc.features);
    if (!up.note.empty() && sc.features.up == perception::UpMode::kLegs)
      LogWarning(s.source + ": " + up.note);
    const std::vector<perception::SkeletonFeatures> feats =
        perception::SequenceFeatures(s, up.up, sc.features);
    std::vector<double> t(s.time_s.size());
    for (size_t k = 0; k < t.size(); ++k) t[k] = s.t0_s + s.time_s[k];
    table.Add({s.id, s.person, s.activity}, s.frame_number, t, feats);
    long inv = 0, sit = 0;
    for (const auto& x : feats) {
      inv += !x.valid;
      sit += x.posture == perception::Posture::kSitting;
    }
    frames += static_cast<long>(feats.size());
    invalid += inv;
    sitting += sit;
    from_legs += up.from_legs;
    seqs.push_back({{"id", s.id},
                    {"source", s.source},
                    {"person", s.person},
                    {"activity", s.activity},
                    {"frames", feats.size()},
                    {"invalid_frames", inv},
                    {"sitting_frames", sit},
                    {"up", {up.up.x(), up.up.y(), up.up.z()}},
                    {"up_from_legs", up.from_legs},
                    {"up_tilt_from_hint_deg", up.tilt_from_hint_deg}});
    progress.Update(static_cast<long long>(i + 1));
  }
  progress.Finish();

  MakeDirs(f.run.out);
  const std::string features_path = JoinPath(f.run.out, "features.csv");
  perception::WriteFeatureTable(features_path, table);
  Json summary = JsonHeader("skeleton-sequences", 1);
  summary["data"] = f.data;
  summary["data_format"] = io::FormatName(format);
  summary["labels_csv"] = f.labels;
  summary["frames"] = frames;
  summary["frames_dropped"] = ds.stats.frames_dropped;
  summary["invalid_frames"] = invalid;
  summary["sitting_frames"] = sitting;
  summary["warnings"] = ds.stats.warnings;
  summary["sequences"] = seqs;
  WriteJsonFile(JoinPath(f.run.out, "sequences.json"), summary);
  WriteProvenance(f.run.out, {{"skeleton_features", sc.features.ToJson()},
                              {"data", f.data},
                              {"format", io::FormatName(format)},
                              {"labels_csv", f.labels},
                              {"fps", f.fps}});
  const double secs = SecondsSince(start);
  LogInfo(internal::Concat(ds.sequences.size(), " sequences, ", frames, " frames (",
                           ds.stats.frames_dropped, " dropped on reading, ", invalid,
                           " without confident joints, ", sitting, " sitting",
                           sc.features.up == perception::UpMode::kLegs
                               ? internal::Concat(", up from the legs in ", from_legs, " of ",
                                                  ds.sequences.size(), " sequences")
                               : std::string(),
                           ") in ", secs, " s -> ", features_path));
}

}  // namespace hsm::pipeline
