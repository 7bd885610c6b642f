#include "hsm/io/group_dataset.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <filesystem>
#include <numbers>
#include <set>
#include <string_view>
#include <system_error>
#include <unordered_map>

#include "hsm/core/error.h"
#include "hsm/core/file.h"
#include "hsm/io/text_lines.h"

namespace hsm::io {
namespace {

namespace fs = std::filesystem;

constexpr double kThetaLimitRad = 2 * std::numbers::pi + 1e-6;

std::string Quoted(std::string_view s) {
  if (s.size() > 40) return "'" + std::string(s.substr(0, 40)) + "...'";
  return "'" + std::string(s) + "'";
}

// Calls fn(where, tokens) for every non-blank line of `text`; where() is "path:line: ", built
// only for an error message.
template <typename Fn>
void ForEachTokenLine(const std::string& path, const std::string& text, Fn&& fn) {
  std::vector<std::string_view> tokens;
  ForEachLine(text, [&](long line_no, std::string_view line) {
    SplitTokens(line, &tokens);
    if (!tokens.empty()) fn([&] { return Where(path, line_no); }, tokens);
  });
}

// `frame <t>` -> true and *t; anything else starting with "frame": DataError.
template <typename W>
bool ParseFrameLine(const std::vector<std::string_view>& tok, const W& where, long* t) {
  if (tok[0] != "frame") return false;
  HSM_CHECK(tok.size() == 2, DataError, where(), "expected 'frame <t>' (one integer), got ",
            tok.size() - 1, " values after 'frame'");
  HSM_CHECK(ParseInt(tok[1], t), DataError, where(), "expected an integer frame t, got ",
            Quoted(tok[1]));
  return true;
}

template <typename W>
void CheckNextT(bool have_prev, long prev, long t, const W& where) {
  if (!have_prev) return;
  HSM_CHECK(t != prev, DataError, where(), "frame ", t, " repeats the previous frame's t");
  HSM_CHECK(t > prev, DataError, where(), "frames out of order: t = ", t, " comes after t = ", prev,
            " (t must increase)");
}

std::vector<GroupFrame> ReadFeatures(const std::string& path, const GroupReadOptions& opt) {
  const std::string text = ReadTextFile(path);
  std::vector<GroupFrame> frames;
  std::set<int> ids;  // ids of the current frame, once it has many people
  ForEachTokenLine(path, text, [&](const auto& where, const std::vector<std::string_view>& tok) {
    long t = 0;
    if (ParseFrameLine(tok, where, &t)) {
      CheckNextT(!frames.empty(), frames.empty() ? 0 : frames.back().t, t, where);
      const size_t expect = frames.empty() ? 0 : frames.back().people.size();
      frames.emplace_back();
      frames.back().t = t;
      frames.back().people.reserve(expect);  // frames mostly hold the last frame's people
      ids.clear();
      return;
    }
    HSM_CHECK(!frames.empty(), DataError, where(),
              "a person line before the first 'frame <t>' line");
    const long ft = frames.back().t;
    HSM_CHECK(tok.size() == 4, DataError, where(), "frame ", ft,
              ": expected 'frame <t>' or a person '<id> <x> <y> <theta>' (4 values), got ",
              tok.size(), " values");
    GroupPerson p;
    HSM_CHECK(ParseInt(tok[0], &p.id), DataError, where(), "frame ", ft,
              ": expected an integer person id, got ", Quoted(tok[0]));
    double v[3];
    static const char* const kNames[3] = {"x", "y", "theta"};
    for (int k = 0; k < 3; ++k) {
      HSM_CHECK(ParseDouble(tok[k + 1], &v[k]), DataError, where(), "frame ", ft, ", person ", p.id,
                ": expected a number for ", kNames[k], ", got ", Quoted(tok[k + 1]));
      HSM_CHECK(std::isfinite(v[k]), DataError, where(), "frame ", ft, ", person ", p.id, ": ",
                kNames[k], " must be finite, got ", Quoted(tok[k + 1]));
    }
    p.x_m = v[0] * opt.unit_m;
    p.y_m = v[1] * opt.unit_m;
    p.theta_rad = v[2];
    HSM_CHECK(
        std::abs(p.x_m) <= opt.max_abs_position_m && std::abs(p.y_m) <= opt.max_abs_position_m,
        DataError, where(), "frame ", ft, ", person ", p.id, ": position (", p.x_m, ", ", p.y_m,
        ") m is absurd (|x|, |y| must be <= ", opt.max_abs_position_m,
        " m; check GroupReadOptions::unit_m)");
    HSM_CHECK(std::abs(p.theta_rad) <= kThetaLimitRad, DataError, where(), "frame ", ft,
              ", person ", p.id, ": theta ", p.theta_rad,
              " rad is outside [-2 pi, 2 pi] (expected radians)");
    // A repeated id: a scan of the frame's people while it has few, a set beyond.
    std::vector<GroupPerson>& people = frames.back().people;
    constexpr size_t kScan = 32;
    bool fresh = true;
    if (people.size() < kScan) {
      for (const GroupPerson& q : people) fresh = fresh && q.id != p.id;
    } else {
      if (ids.empty())
        for (const GroupPerson& q : people) ids.insert(q.id);
      fresh = ids.insert(p.id).second;
    }
    HSM_CHECK(fresh, DataError, where(), "frame ", ft, ": person id ", p.id,
              " appears twice in the frame");
    people.push_back(p);
  });
  return frames;
}

void ReadGroundTruth(const std::string& path, std::vector<GroupFrame>* frames) {
  const std::string text = ReadTextFile(path);
  std::unordered_map<long, size_t> index;  // t -> frame index
  for (size_t i = 0; i < frames->size(); ++i) index[(*frames)[i].t] = i;
  GroupFrame* cur = nullptr;
  bool have_prev = false;
  long prev = 0;
  std::set<int> ids;  // ids of the current ground-truth frame
  ForEachTokenLine(path, text, [&](const auto& where, const std::vector<std::string_view>& tok) {
    long t = 0;
    if (ParseFrameLine(tok, where, &t)) {
      CheckNextT(have_prev, prev, t, where);
      have_prev = true;
      prev = t;
      const auto it = index.find(t);
      HSM_CHECK(it != index.end(), DataError, where(), "ground-truth frame ", t,
                " has no frame in features.txt");
      cur = &(*frames)[it->second];
      cur->annotated = true;
      ids.clear();
      return;
    }
    HSM_CHECK(cur != nullptr, DataError, where(), "a group line before the first 'frame <t>' line");
    std::vector<int> group;
    for (const auto& s : tok) {
      int id = 0;
      HSM_CHECK(ParseInt(s, &id), DataError, where(), "frame ", cur->t,
                ": expected a group as integer member ids, got ", Quoted(s));
      HSM_CHECK(ids.insert(id).second, DataError, where(), "frame ", cur->t, ": person id ", id,
                " is listed twice in the frame's ground truth");
      group.push_back(id);
    }
    HSM_CHECK(group.size() >= 2, DataError, where(), "frame ", cur->t,
              ": a ground-truth group needs at least 2 members, got ", group.size());
    std::sort(group.begin(), group.end());
    for (int id : group) {
      const bool present = std::any_of(cur->people.begin(), cur->people.end(),
                                       [id](const GroupPerson& p) { return p.id == id; });
      if (!present) ++cur->missing_members;
    }
    cur->groups.push_back(std::move(group));
  });
}

}  // namespace

void GroupReadOptions::Check() const {
  HSM_CHECK(std::isfinite(unit_m) && unit_m > 0, ConfigError,
            "group reader unit_m must be a positive number of metres per file unit, got ", unit_m);
  HSM_CHECK(std::isfinite(max_abs_position_m) && max_abs_position_m > 0, ConfigError,
            "group reader max_abs_position_m must be a positive number of metres, got ",
            max_abs_position_m);
}

long GroupSequence::Detections() const {
  long n = 0;
  for (const auto& f : frames) n += static_cast<long>(f.people.size());
  return n;
}
long GroupSequence::AnnotatedFrames() const {
  return std::count_if(frames.begin(), frames.end(),
                       [](const GroupFrame& f) { return f.annotated; });
}
long GroupSequence::GroundTruthGroups() const {
  long n = 0;
  for (const auto& f : frames) n += static_cast<long>(f.groups.size());
  return n;
}
long GroupSequence::MissingMembers() const {
  long n = 0;
  for (const auto& f : frames) n += f.missing_members;
  return n;
}

GroupSequence ReadGroupSequence(const std::string& dir, const GroupReadOptions& options) {
  options.Check();
  GroupSequence seq;
  seq.dir = dir;
  fs::path norm = fs::path(dir).lexically_normal();
  if (norm.filename().empty()) norm = norm.parent_path();  // "a/b/" -> "a/b"
  seq.name = norm.filename().string();
  const std::string features = JoinPath(dir, "features.txt");
  HSM_CHECK(fs::is_regular_file(features), IoError, features,
            ": no such file (a group sequence folder needs features.txt)");
  seq.frames = ReadFeatures(features, options);
  const std::string gt = JoinPath(dir, "groundtruth.txt");
  if (fs::exists(gt)) ReadGroundTruth(gt, &seq.frames);
  const std::string settings = JoinPath(dir, "settings.json");
  if (fs::exists(settings)) seq.settings = ReadJsonFile(settings);
  return seq;
}

namespace {

void FindSequenceDirs(const fs::path& dir, std::vector<fs::path>* out) {
  if (fs::is_regular_file(dir / "features.txt")) {
    out->push_back(dir);
    return;
  }
  std::error_code ec;
  for (const auto& e : fs::directory_iterator(dir, ec))
    if (e.is_directory()) FindSequenceDirs(e.path(), out);
  HSM_CHECK(!ec, IoError, dir.string(), ": cannot list folder: ", ec.message());
}

}  // namespace

std::vector<GroupSequence> LoadGroupSequences(const std::string& root_or_dir,
                                              const GroupReadOptions& options) {
  options.Check();
  const fs::path root(root_or_dir);
  HSM_CHECK(fs::is_directory(root), IoError, root_or_dir, ": not a folder");
  if (fs::is_regular_file(root / "features.txt")) return {ReadGroupSequence(root_or_dir, options)};
  std::vector<fs::path> dirs;
  FindSequenceDirs(root, &dirs);
  HSM_CHECK(!dirs.empty(), DataError, root_or_dir,
            ": no group sequence (no folder below it holds features.txt)");
  std::vector<std::pair<std::string, fs::path>> named;
  for (const auto& d : dirs) named.emplace_back(PathBelow(d.string(), root_or_dir), d);
  std::sort(named.begin(), named.end());
  std::vector<GroupSequence> out;
  for (const auto& [name, d] : named) {
    out.push_back(ReadGroupSequence(d.string(), options));
    out.back().name = name;
  }
  return out;
}

}  // namespace hsm::io
