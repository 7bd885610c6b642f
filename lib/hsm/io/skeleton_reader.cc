#include "hsm/io/skeleton_reader.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <cctype>
#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <functional>
#include <initializer_list>
#include <limits>
#include <map>
#include <set>
#include <unordered_map>
#include <utility>

#include "hsm/core/error.h"
#include "hsm/core/file.h"
#include "hsm/core/json.h"
#include "hsm/core/limits.h"
#include "hsm/core/log.h"
#include "hsm/io/bag_skeletons.h"
#include "hsm/io/text_lines.h"

namespace hsm::io {
namespace {

struct Format {
  SkeletonFormat format;
  const char* name;
  const char* pattern;  // file names a folder of this format holds
};
constexpr Format kFormats[] = {
    {SkeletonFormat::kCad60, "cad60", "*.txt"},
    {SkeletonFormat::kKard, "kard", "aAA_sSS_eEE_realworld.txt"},
    {SkeletonFormat::kFlorence, "florence", "aAA_sS_idN.txt"},
    {SkeletonFormat::kUtkinect, "utkinect", "aAA_sSS_eEE.txt"},
    {SkeletonFormat::kHsm, "hsm", "*.jsonl"},
    {SkeletonFormat::kRosbag, "rosbag", "*.bag"},
};
const Format& FormatInfo(SkeletonFormat f) {
  for (const Format& x : kFormats)
    if (x.format == f) return x;
  return kFormats[0];  // unreachable: every enumerator is in the table
}

namespace fs = std::filesystem;
using geometry::Joint;
using geometry::kJointCount;
using geometry::Skeleton;
using geometry::SkeletonSequence;

constexpr double kDefaultFps = 30.0;

constexpr int J(Joint j) { return static_cast<int>(j); }

bool IsSpace(char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\v' || c == '\f'; }

std::string_view Trim(std::string_view s) {
  while (!s.empty() && IsSpace(s.front())) s.remove_prefix(1);
  while (!s.empty() && IsSpace(s.back())) s.remove_suffix(1);
  return s;
}

// A quoted excerpt of a token for error messages (at most 40 characters).
std::string Quoted(std::string_view s) {
  if (s.size() > 40) return "'" + std::string(s.substr(0, 40)) + "...'";
  return "'" + std::string(s) + "'";
}

// Parses a whole token as a double: from_chars, plus a leading '+'; "nan" / "inf" are accepted
// (the callers drop such frames); a number too large for a double gives +-inf, one too small
// gives its denormal or 0 (strtod's results).
bool ParseDouble(const char* b, const char* e, double* out) {
  if (b < e && *b == '+') {
    ++b;
    if (b < e && (*b == '+' || *b == '-')) return false;
  }
  if (b == e) return false;
  const auto [ptr, ec] = std::from_chars(b, e, *out);
  if (ptr != e) return false;
  if (ec == std::errc::result_out_of_range) {
    const std::string s(b, e);
    *out = std::strtod(s.c_str(), nullptr);
    return true;
  }
  return ec == std::errc();
}

// Reads the whole file into *text with one read of its size, reusing *text's memory (a data set
// is hundreds of small files: ReadTextFile's stream copies and fresh buffers cost a third of the
// KARD load time). Throws IoError naming the path.
void ReadWholeFile(const std::string& path, std::string* text) {
  const int fd = ::open(path.c_str(), O_RDONLY);
  HSM_CHECK(fd >= 0, IoError, path, ": cannot open: ", std::strerror(errno));
  struct stat st {};
  bool ok = ::fstat(fd, &st) == 0;
  const size_t size = ok && st.st_size > 0 ? static_cast<size_t>(st.st_size) : 0;
  if (text->size() < size + 1) text->resize(size + 1);  // +1: detects a file that grew
  size_t done = 0;
  while (ok) {
    if (done == text->size()) text->resize(2 * text->size());
    const ssize_t n = ::read(fd, text->data() + done, text->size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) ok = false;
    if (n <= 0) break;
    done += static_cast<size_t>(n);
  }
  const int err = errno;
  ::close(fd);
  HSM_CHECK(ok, IoError, path, ": read error: ", std::strerror(err));
  text->resize(done);
}

// A sequence's frames are held in memory: a clear error when they outgrow limits.max_memory_mb.
void CheckGrowth(const SkeletonSequence& seq, const std::string& path) {
  if ((seq.frames.size() & 65535) == 0)
    CheckMemory(internal::Concat("reading ", path, " (", seq.frames.size(), " frames so far)"));
}

void AddWarning(SkeletonReadStats* stats, const std::string& msg) {
  if (stats) {
    stats->warnings.push_back(msg);
  } else {
    LogWarning(msg);
  }
}

double Fps(const SkeletonReadOptions& opt, const std::string& path) {
  HSM_CHECK(std::isfinite(opt.fps) && opt.fps >= 0, ConfigError, Where(path),
            "frame rate must be > 0 (or 0 for the format's default), not ", opt.fps);
  return opt.fps > 0 ? opt.fps : kDefaultFps;
}

SkeletonSequence NewSequence(const std::string& path) {
  SkeletonSequence s;
  s.id = fs::path(path).stem().string();
  s.source = path;
  s.up_hint = Eigen::Vector3d(0, 1, 0);
  return s;
}

// Counts dropped frames of one file and reports them once.
struct Drops {
  long count = 0;
  long first_line = 0;
  long first_frame = 0;
  void Add(long line, long frame) {
    if (count++ == 0) {
      first_line = line;
      first_frame = frame;
    }
  }
  // Warning, or DataError when nothing is left; `total` = frames in the file, `empty` says why
  // a file without frames has none.
  void Finish(const std::string& path, long kept, long total, const char* frame_word,
              const char* empty, SkeletonReadStats* stats) const {
    HSM_CHECK(total > 0, DataError, Where(path), "no frames (", empty, ")");
    HSM_CHECK(kept > 0, DataError, Where(path), "no frames: all ", total,
              " frames have non-finite coordinates (nan / inf)");
    if (count > 0)
      AddWarning(stats, internal::Concat(Where(path, first_line), count, " of ", total,
                                         " frames dropped for non-finite coordinates (first: ",
                                         frame_word, " ", first_frame, ")"));
  }
};

// ---- Line-per-joint formats (KARD, Florence, UTKinect) -------------------------------------

struct LineLayout {
  const char* name;
  int lines_per_frame;
  double to_mm;
  std::array<int, 20> joint;  // per line within a frame: our joint index, or -1 (not kept)
};

// KARD's "right" lines (3-5, 10-12) hold the joints with the smaller x, i.e. the person's
// anatomical LEFT side as the other sets and our model name it: KARD's left/right names are
// mirrored, so its "right" lines are read into our left joints and its "left" lines into our
// right joints. Then, as in every other set, the left joints have the smaller x.
constexpr LineLayout kKardLayout = {"KARD",
                                    15,
                                    1.0,
                                    {J(Joint::kHead),
                                     J(Joint::kNeck),
                                     J(Joint::kLeftShoulder),   // 3 "right shoulder"
                                     J(Joint::kLeftElbow),      // 4 "right elbow"
                                     J(Joint::kLeftHand),       // 5 "right hand"
                                     J(Joint::kRightShoulder),  // 6 "left shoulder"
                                     J(Joint::kRightElbow),     // 7 "left elbow"
                                     J(Joint::kRightHand),      // 8 "left hand"
                                     J(Joint::kTorso),
                                     J(Joint::kLeftHip),    // 10 "right hip"
                                     J(Joint::kLeftKnee),   // 11 "right knee"
                                     J(Joint::kLeftFoot),   // 12 "right foot"
                                     J(Joint::kRightHip),   // 13 "left hip"
                                     J(Joint::kRightKnee),  // 14 "left knee"
                                     J(Joint::kRightFoot),  // 15 "left foot"
                                     -1,
                                     -1,
                                     -1,
                                     -1,
                                     -1}};

constexpr LineLayout kFlorenceLayout = {"Florence",
                                        15,
                                        1.0,
                                        {J(Joint::kHead),
                                         J(Joint::kNeck),
                                         J(Joint::kTorso) /* spine */,
                                         J(Joint::kLeftShoulder),
                                         J(Joint::kLeftElbow),
                                         J(Joint::kLeftHand) /* wrist */,
                                         J(Joint::kRightShoulder),
                                         J(Joint::kRightElbow),
                                         J(Joint::kRightHand) /* wrist */,
                                         J(Joint::kLeftHip),
                                         J(Joint::kLeftKnee),
                                         J(Joint::kLeftFoot) /* ankle */,
                                         J(Joint::kRightHip),
                                         J(Joint::kRightKnee),
                                         J(Joint::kRightFoot) /* ankle */,
                                         -1,
                                         -1,
                                         -1,
                                         -1,
                                         -1}};

// Kinect SDK order: HipCenter, Spine, ShoulderCenter, Head, ShoulderLeft, ElbowLeft, WristLeft,
// HandLeft, ShoulderRight, ElbowRight, WristRight, HandRight, HipLeft, KneeLeft, AnkleLeft,
// FootLeft, HipRight, KneeRight, AnkleRight, FootRight.
constexpr LineLayout kUtkinectLayout = {
    "UTKinect",
    20,
    1000.0,
    {-1 /* HipCenter */,       J(Joint::kTorso),      J(Joint::kNeck),     J(Joint::kHead),
     J(Joint::kLeftShoulder),  J(Joint::kLeftElbow),  -1 /* WristLeft */,  J(Joint::kLeftHand),
     J(Joint::kRightShoulder), J(Joint::kRightElbow), -1 /* WristRight */, J(Joint::kRightHand),
     J(Joint::kLeftHip),       J(Joint::kLeftKnee),   -1 /* AnkleLeft */,  J(Joint::kLeftFoot),
     J(Joint::kRightHip),      J(Joint::kRightKnee),  -1 /* AnkleRight */, J(Joint::kRightFoot)}};

SkeletonSequence ReadJointLines(const std::string& path, const std::string& text,
                                const LineLayout& layout, double fps, SkeletonReadStats* stats) {
  SkeletonSequence seq = NewSequence(path);
  const int lpf = layout.lines_per_frame;
  const size_t approx_frames =
      static_cast<size_t>(std::count(text.begin(), text.end(), '\n')) / static_cast<size_t>(lpf) +
      1;
  seq.frames.reserve(approx_frames);
  seq.time_s.reserve(approx_frames);
  seq.frame_number.reserve(approx_frames);

  const char* p = text.data();
  const char* const end = p + text.size();
  long line = 0;
  long blank_line = 0;  // first blank line not yet followed by data
  long frame = 0;       // 0-based index of the frame being read
  long frame_line = 0;  // its first line
  int in_frame = 0;     // lines of it read so far
  bool finite = true;
  long first_kept = -1;
  Drops drops;
  Skeleton cur;
  while (p < end) {
    const char* nl = static_cast<const char*>(std::memchr(p, '\n', static_cast<size_t>(end - p)));
    const char* const le = nl ? nl : end;
    ++line;
    const char* q = p;
    p = nl ? nl + 1 : end;
    while (q < le && IsSpace(*q)) ++q;
    if (q == le) {
      if (!blank_line) blank_line = line;
      continue;
    }
    HSM_CHECK(!blank_line, DataError, Where(path, blank_line), "empty line inside the data (",
              layout.name, " has one `x y z` line per joint, ", lpf, " per frame)");
    if (in_frame == 0) frame_line = line;
    double v[3] = {0, 0, 0};
    int n = 0;
    while (q < le) {
      const char* tok = q;
      while (q < le && !IsSpace(*q)) ++q;
      if (n < 3 && !ParseDouble(tok, q, &v[n]))
        throw DataError(internal::Concat(
            Where(path, line), "frame ", frame, " (0-based), joint line ", in_frame + 1, " of ",
            lpf, ": ", Quoted(std::string_view(tok, static_cast<size_t>(q - tok))),
            " is not a number"));
      ++n;
      while (q < le && IsSpace(*q)) ++q;
    }
    HSM_CHECK(n == 3, DataError, Where(path, line), "frame ", frame, " (0-based), joint line ",
              in_frame + 1, " of ", lpf, ": ", n, " values, expected 3 (x y z)");
    finite = finite && std::isfinite(v[0]) && std::isfinite(v[1]) && std::isfinite(v[2]);
    const int j = layout.joint[static_cast<size_t>(in_frame)];
    if (j >= 0) {
      cur.position_mm[static_cast<size_t>(j)] =
          Eigen::Vector3d(v[0] * layout.to_mm, v[1] * layout.to_mm, v[2] * layout.to_mm);
    }
    if (++in_frame == lpf) {
      if (finite) {
        if (first_kept < 0) first_kept = frame;
        seq.frames.push_back(cur);
        seq.time_s.push_back(static_cast<double>(frame - first_kept) / fps);
        seq.frame_number.push_back(frame);
        CheckGrowth(seq, path);
      } else {
        drops.Add(frame_line, frame);
      }
      ++frame;
      in_frame = 0;
      finite = true;
    }
  }
  HSM_CHECK(in_frame == 0, DataError, Where(path, frame_line), "incomplete frame ", frame,
            " (0-based, from line ", frame_line, "): the file ends after ", in_frame, " of ", lpf,
            " joint lines (", layout.name, " has ", lpf, " lines per frame; the file has ",
            frame_line - 1 + in_frame, " data lines, not a multiple of ", lpf, ")");
  drops.Finish(path, static_cast<long>(seq.frames.size()), frame, "frame", "empty file", stats);
  if (stats) {
    stats->frames_read += static_cast<long>(seq.frames.size());
    stats->frames_dropped += drops.count;
  }
  return seq;
}

// ---- CAD-60 ----------------------------------------------------------------------------------

constexpr int kCadValues = 171;  // frame + 11 x 14 + 4 x 4
// CAD-60 joint order -> our joints.
constexpr std::array<Joint, kJointCount> kCadJoints = {
    Joint::kHead,      Joint::kNeck,          Joint::kTorso,      Joint::kLeftShoulder,
    Joint::kLeftElbow, Joint::kRightShoulder, Joint::kRightElbow, Joint::kLeftHip,
    Joint::kLeftKnee,  Joint::kRightHip,      Joint::kRightKnee,  Joint::kLeftHand,
    Joint::kRightHand, Joint::kLeftFoot,      Joint::kRightFoot};

// Index of CAD-60 joint c's (0-based) x value in the comma-split line.
constexpr int CadPosition(int c) { return c < 11 ? 1 + 14 * c + 10 : 155 + 4 * (c - 11); }

std::string CadValueName(int k) {
  if (k == 0) return "the frame number";
  const int c = k < 155 ? (k - 1) / 14 : 11 + (k - 155) / 4;
  const int off = k < 155 ? (k - 1) % 14 : 10 + (k - 155) % 4;
  static constexpr const char* kOff[14] = {"R11", "R12",
                                           "R13", "R21",
                                           "R22", "R23",
                                           "R31", "R32",
                                           "R33", "orientation confidence",
                                           "x",   "y",
                                           "z",   "position confidence"};
  return internal::Concat(geometry::JointName(kCadJoints[static_cast<size_t>(c)]), " ", kOff[off]);
}

SkeletonSequence ReadCad60(const std::string& path, const std::string& text, double fps,
                           SkeletonReadStats* stats) {
  SkeletonSequence seq = NewSequence(path);
  const size_t approx = static_cast<size_t>(std::count(text.begin(), text.end(), '\n')) + 1;
  seq.frames.reserve(approx);
  seq.time_s.reserve(approx);
  seq.frame_number.reserve(approx);

  const char* p = text.data();
  const char* const end = p + text.size();
  long line = 0, blank_line = 0, end_line = 0, total = 0;
  long first_kept = -1, last_frame = -1, last_frame_line = 0;
  Drops drops;
  std::array<std::string_view, kCadValues> fields;
  std::array<double, kCadValues> v;
  while (p < end) {
    const char* nl = static_cast<const char*>(std::memchr(p, '\n', static_cast<size_t>(end - p)));
    const char* const le = nl ? nl : end;
    ++line;
    const std::string_view s = Trim(std::string_view(p, static_cast<size_t>(le - p)));
    p = nl ? nl + 1 : end;
    if (s.empty()) {
      if (!blank_line) blank_line = line;
      continue;
    }
    HSM_CHECK(!end_line, DataError, Where(path, line), "content after the END line (line ",
              end_line, "): ", Quoted(s));
    HSM_CHECK(!blank_line, DataError, Where(path, blank_line),
              "empty line inside the data (CAD-60 has one line per frame, then END)");
    if (s == "END") {
      end_line = line;
      continue;
    }
    // Split on commas; one trailing comma is allowed.
    size_t n = 0;
    size_t pos = 0;
    const std::string_view body = s.back() == ',' ? s.substr(0, s.size() - 1) : s;
    while (true) {
      const size_t c = body.find(',', pos);
      const std::string_view f = Trim(body.substr(pos, c == std::string_view::npos ? c : c - pos));
      if (n < fields.size()) fields[n] = f;
      ++n;
      if (c == std::string_view::npos) break;
      pos = c + 1;
    }
    long number = -1;
    {
      const std::string_view f = fields[0];
      const auto [ptr, ec] = std::from_chars(f.data(), f.data() + f.size(), number);
      HSM_CHECK(ec == std::errc() && ptr == f.data() + f.size() && number >= 0, DataError,
                Where(path, line), Quoted(f),
                " is not a frame number (expected an integer >= 0 as the first value)");
    }
    HSM_CHECK(n == kCadValues, DataError, Where(path, line), "frame ", number, ": ", n,
              " values, expected ", kCadValues,
              " (frame number, 11 joints x 14, 4 joints x 4; one trailing comma allowed)");
    HSM_CHECK(number > last_frame, DataError, Where(path, line), "frame ", number,
              " does not come after frame ", last_frame, " (line ", last_frame_line,
              "; frame numbers must increase)");
    last_frame = number;
    last_frame_line = line;
    ++total;
    for (int k = 1; k < kCadValues; ++k) {
      const std::string_view f = fields[static_cast<size_t>(k)];
      HSM_CHECK(ParseDouble(f.data(), f.data() + f.size(), &v[static_cast<size_t>(k)]), DataError,
                Where(path, line), "frame ", number, ", value ", k, " (", CadValueName(k),
                "): ", Quoted(f), " is not a number");
    }
    Skeleton sk;
    bool finite = true;
    for (int c = 0; c < kJointCount; ++c) {
      const int x = CadPosition(c);
      const size_t j = static_cast<size_t>(kCadJoints[static_cast<size_t>(c)]);
      sk.position_mm[j] = Eigen::Vector3d(v[static_cast<size_t>(x)], v[static_cast<size_t>(x) + 1],
                                          v[static_cast<size_t>(x) + 2]);
      finite = finite && sk.position_mm[j].allFinite();
      const double conf = v[static_cast<size_t>(x) + 3];
      HSM_CHECK(conf >= 0 && conf <= 1, DataError, Where(path, line), "frame ", number, ", value ",
                x + 3, " (", CadValueName(x + 3), "): ", conf, " is not in [0, 1]");
      sk.confidence[j] = static_cast<float>(conf);
    }
    if (!finite) {
      drops.Add(line, number);
      continue;
    }
    if (first_kept < 0) first_kept = number;
    seq.frames.push_back(sk);
    seq.time_s.push_back(static_cast<double>(number - first_kept) / fps);
    seq.frame_number.push_back(number);
    CheckGrowth(seq, path);
  }
  drops.Finish(path, static_cast<long>(seq.frames.size()), total, "frame number",
               end_line ? "only an END line" : "empty file", stats);
  if (!end_line)
    AddWarning(stats, Where(path) +
                          "no END line (CAD-60 files end with one): the file may be "
                          "truncated; its " +
                          std::to_string(total) + " frames are read");
  if (stats) {
    stats->frames_read += static_cast<long>(seq.frames.size());
    stats->frames_dropped += drops.count;
  }
  return seq;
}

// ---- hsm skeleton log ----------------------------------------------------------------------

constexpr int kHsmVersion = 1;

void CheckKeys(const Json& j, std::initializer_list<std::string_view> allowed,
               const std::string& where, const char* what) {
  HSM_CHECK(j.is_object(), DataError, where, what, " must be a JSON object, found ", j.type_name());
  for (const auto& item : j.items()) {
    bool known = false;
    for (std::string_view a : allowed) known = known || item.key() == a;
    if (!known) {
      std::string all;
      for (std::string_view a : allowed) all += (all.empty() ? "" : ", ") + std::string(a);
      throw DataError(where + "unknown key '" + item.key() + "' in " + what + " (known: " + all +
                      ")");
    }
  }
}

Json JointNamesJson() {
  Json names = Json::array();
  for (int i = 0; i < kJointCount; ++i) names.push_back(geometry::JointName(static_cast<Joint>(i)));
  return names;
}

void ParseHsmHeader(const Json& j, const std::string& path, long line) {
  const std::string where = Where(path, line);
  HSM_CHECK(j.is_object() && j.contains("format"), DataError, where,
            "the first line must be the header {\"format\": \"hsm.skeletons\", ...}");
  CheckKeys(j, {"format", "version", "hsm_version", "units", "joints"}, where, "the header");
  CheckJsonFormat(j, "skeletons", kHsmVersion, path + ":" + std::to_string(line));
  if (const auto it = j.find("hsm_version"); it != j.end())
    HSM_CHECK(it->is_string(), DataError, where, "header: hsm_version must be a string");
  const auto units = j.find("units");
  HSM_CHECK(units != j.end() && units->is_string() && *units == "mm", DataError, where,
            "header: units must be \"mm\"",
            units == j.end() ? std::string(" (missing)") : ", not " + units->dump());
  const auto joints = j.find("joints");
  HSM_CHECK(joints != j.end(), DataError, where, "header: missing key 'joints'");
  HSM_CHECK(*joints == JointNamesJson(), DataError, where, "header: joints must be ",
            JointNamesJson().dump(), ", not ", joints->dump());
}

struct HsmTrack {
  SkeletonSequence seq;
  double first_t = 0, last_t = 0;
  long last_t_line = 0;
  bool any = false;  // a record was seen (kept or dropped)
  long records = 0;
  long first_line = 0;
  std::string person, activity;  // as in the track's first record ("" = absent)
};

std::vector<SkeletonSequence> ReadHsm(const std::string& path, const std::string& text,
                                      SkeletonReadStats* stats) {
  std::vector<HsmTrack> tracks;
  std::unordered_map<std::string, size_t> index;
  const char* p = text.data();
  const char* const end = p + text.size();
  long line = 0, total = 0;
  bool header = false;
  Drops drops;
  while (p < end) {
    const char* nl = static_cast<const char*>(std::memchr(p, '\n', static_cast<size_t>(end - p)));
    const char* const le = nl ? nl : end;
    ++line;
    const std::string_view s = Trim(std::string_view(p, static_cast<size_t>(le - p)));
    p = nl ? nl + 1 : end;
    if (s.empty()) continue;
    const std::string where = Where(path, line);
    Json j;
    try {
      j = ParseJsonLine(s, where);
    } catch (const DataError& e) {
      // JSON has no NaN / Infinity literals (Python's json.dumps writes them by default).
      throw DataError(std::string(e.what()) +
                      " (write a non-finite coordinate as null: its frame is then dropped)");
    }
    if (!header) {
      ParseHsmHeader(j, path, line);
      header = true;
      continue;
    }
    CheckKeys(j, {"t", "track", "frame", "joints", "person", "activity"}, where, "a record");
    const auto t_it = j.find("t");
    HSM_CHECK(t_it != j.end(), DataError, where, "missing key 't' (seconds)");
    HSM_CHECK(t_it->is_number(), DataError, where, "t must be a number, found ", t_it->type_name());
    const double t = t_it->get<double>();
    HSM_CHECK(std::isfinite(t), DataError, where, "t must be finite");
    const auto tr_it = j.find("track");
    HSM_CHECK(tr_it != j.end(), DataError, where, "missing key 'track'");
    HSM_CHECK(tr_it->is_string() && !tr_it->get_ref<const std::string&>().empty(), DataError, where,
              "track must be a non-empty string, found ", tr_it->dump());
    const std::string& track_id = tr_it->get_ref<const std::string&>();
    const auto fr_it = j.find("frame");
    HSM_CHECK(fr_it != j.end(), DataError, where, "missing key 'frame'");
    HSM_CHECK(fr_it->is_number_integer() && fr_it->get<long long>() >= 0, DataError, where,
              "frame must be an integer >= 0, found ", fr_it->dump());
    const long frame = static_cast<long>(fr_it->get<long long>());
    std::string person, activity;
    if (const auto it = j.find("person"); it != j.end()) {
      HSM_CHECK(it->is_string(), DataError, where, "person must be a string, found ",
                it->type_name());
      person = it->get<std::string>();
    }
    if (const auto it = j.find("activity"); it != j.end()) {
      HSM_CHECK(it->is_string(), DataError, where, "activity must be a string, found ",
                it->type_name());
      activity = it->get<std::string>();
    }

    const auto jo_it = j.find("joints");
    HSM_CHECK(jo_it != j.end(), DataError, where, "missing key 'joints'");
    HSM_CHECK(jo_it->is_array(), DataError, where, "joints must be an array of ", kJointCount,
              " [x, y, z, conf] arrays, found ", jo_it->type_name());
    HSM_CHECK(jo_it->size() == static_cast<size_t>(kJointCount), DataError, where, "joints has ",
              jo_it->size(), " entries, expected ", kJointCount,
              " (one [x, y, z, conf] per joint)");
    Skeleton sk;
    bool finite = true;
    for (int i = 0; i < kJointCount; ++i) {
      const Json& a = (*jo_it)[static_cast<size_t>(i)];
      const std::string_view name = geometry::JointName(static_cast<Joint>(i));
      HSM_CHECK(a.is_array() && a.size() == 4, DataError, where, "joints[", i, "] (", name,
                ") must be [x, y, z, conf], found ", a.dump());
      for (int k = 0; k < 3; ++k) {
        const Json& c = a[static_cast<size_t>(k)];
        if (c.is_null()) {
          sk.position_mm[static_cast<size_t>(i)][k] = std::nan("");
          finite = false;
          continue;
        }
        HSM_CHECK(c.is_number(), DataError, where, "joints[", i, "] (", name, "): ", "xyz"[k],
                  " must be a number (or null), found ", c.dump());
        const double v = c.get<double>();
        finite = finite && std::isfinite(v);
        sk.position_mm[static_cast<size_t>(i)][k] = v;
      }
      const Json& c = a[3];
      HSM_CHECK(c.is_number() && c.get<double>() >= 0 && c.get<double>() <= 1, DataError, where,
                "joints[", i, "] (", name, "): conf must be a number in [0, 1], found ", c.dump());
      sk.confidence[static_cast<size_t>(i)] = static_cast<float>(c.get<double>());
    }

    auto [it, inserted] = index.try_emplace(track_id, tracks.size());
    if (inserted) {
      tracks.emplace_back();
      HsmTrack& nt = tracks.back();
      nt.seq = NewSequence(path);
      nt.seq.id = track_id;
      nt.first_line = line;
      nt.person = person;
      nt.activity = activity;
      nt.seq.person = person;
      nt.seq.activity = activity;
    }
    HsmTrack& tr = tracks[it->second];
    HSM_CHECK(person == tr.person, DataError, where, "track '", track_id, "': person '", person,
              "' differs from '", tr.person, "' of line ", tr.first_line,
              " (must be the same in every record of a track; absent = \"\")");
    HSM_CHECK(activity == tr.activity, DataError, where, "track '", track_id, "': activity '",
              activity, "' differs from '", tr.activity, "' of line ", tr.first_line,
              " (must be the same in every record of a track; absent = \"\")");
    HSM_CHECK(!tr.any || t >= tr.last_t, DataError, where, "track '", track_id, "': t = ", t,
              " goes backwards (line ", tr.last_t_line, " has t = ", tr.last_t,
              "; t must not decrease within a track)");
    tr.any = true;
    tr.last_t = t;
    tr.last_t_line = line;
    ++tr.records;
    ++total;
    if (!finite) {
      drops.Add(line, frame);
      continue;
    }
    if (tr.seq.frames.empty()) {
      tr.first_t = t;
      tr.seq.t0_s = t;
    }
    tr.seq.frames.push_back(sk);
    tr.seq.time_s.push_back(t - tr.first_t);
    tr.seq.frame_number.push_back(frame);
    CheckGrowth(tr.seq, path);
  }
  HSM_CHECK(header, DataError, Where(path), "no frames (empty file)");
  long kept = 0;
  for (const auto& tr : tracks) kept += static_cast<long>(tr.seq.frames.size());
  drops.Finish(path, kept, total, "frame", "only the header line", stats);
  std::vector<SkeletonSequence> out;
  out.reserve(tracks.size());
  for (auto& tr : tracks) {
    HSM_CHECK(!tr.seq.frames.empty(), DataError, Where(path, tr.first_line), "track '", tr.seq.id,
              "': no frames: all ", tr.records,
              " of its records have non-finite coordinates (null)");
    out.push_back(std::move(tr.seq));
  }
  if (stats) {
    stats->frames_read += kept;
    stats->frames_dropped += drops.count;
  }
  return out;
}

// ---- Writer helpers --------------------------------------------------------------------------

// Shortest round-trip form; always with a '.' or exponent so that it reads back as a double
// (also -0.0).
void AppendDouble(std::string* out, double v) {
  char buf[40];
  const auto [ptr, ec] = std::to_chars(buf, buf + sizeof(buf), v);
  (void)ec;
  std::string_view s(buf, static_cast<size_t>(ptr - buf));
  out->append(s);
  if (s.find_first_of(".e") == std::string_view::npos) out->append(".0");
}

void AppendJsonString(std::string* out, const std::string& s, const std::string& what) {
  try {
    out->append(Json(s).dump());
  } catch (const Json::exception& e) {
    throw DataError(what + ": not valid UTF-8: " + e.what());
  }
}

// ---- Data sets -------------------------------------------------------------------------------

struct NameLabels {
  bool matches = false;
  std::string person, activity;  // activity "" when the number is outside the table
  int activity_number = 0;
};

const std::array<const char*, 18> kKardActivities = {"horizontal_arm_wave",
                                                     "high_arm_wave",
                                                     "two_hand_wave",
                                                     "catch_cap",
                                                     "high_throw",
                                                     "draw_x",
                                                     "draw_tick",
                                                     "toss_paper",
                                                     "forward_kick",
                                                     "side_kick",
                                                     "take_umbrella",
                                                     "bend",
                                                     "hand_clap",
                                                     "walk",
                                                     "phone_call",
                                                     "drink",
                                                     "sit_down",
                                                     "stand_up"};
const std::array<const char*, 9> kFlorenceActivities = {
    "wave",     "drink_from_bottle", "answer_phone", "clap", "tight_lace",
    "sit_down", "stand_up",          "read_watch",   "bow"};
const std::array<const char*, 10> kUtkinectActivities = {
    "walk",  "sit_down", "stand_up", "pick_up",    "carry",
    "throw", "push",     "pull",     "wave_hands", "clap_hands"};

// Reads the run of decimal digits at s[*pos]: exactly `digits` of them (1 to 6 when 0).
bool Digits(std::string_view s, size_t* pos, int digits, int* value) {
  size_t i = *pos;
  while (i < s.size() && s[i] >= '0' && s[i] <= '9') ++i;
  const size_t n = i - *pos;
  if (n == 0 || n > 6 || (digits > 0 && n != static_cast<size_t>(digits))) return false;
  int v = 0;
  for (size_t k = *pos; k < i; ++k) v = v * 10 + (s[k] - '0');
  *pos = i;
  *value = v;
  return true;
}

bool Literal(std::string_view s, size_t* pos, std::string_view lit) {
  if (s.substr(*pos, lit.size()) != lit) return false;
  *pos += lit.size();
  return true;
}

template <size_t N>
std::string Activity(const std::array<const char*, N>& table, int number) {
  return number >= 1 && number <= static_cast<int>(N) ? table[static_cast<size_t>(number - 1)] : "";
}

std::string PersonName(int s) {
  char buf[16];
  std::snprintf(buf, sizeof(buf), "s%02d", s);
  return buf;
}

// "a<AA>_s<S><mid><X><suffix>": activity AA (2 digits), subject S (`s_digits` digits, 0 = any
// count), then `mid`, a number X (`x_digits`, 0 = any) and `suffix`, nothing after it.
bool PersonActivityName(std::string_view name, int s_digits, std::string_view mid, int x_digits,
                        std::string_view suffix, int* activity, int* subject) {
  size_t pos = 0;
  int x = 0;
  return Literal(name, &pos, "a") && Digits(name, &pos, 2, activity) && Literal(name, &pos, "_s") &&
         Digits(name, &pos, s_digits, subject) && Literal(name, &pos, mid) &&
         Digits(name, &pos, x_digits, &x) && Literal(name, &pos, suffix) && pos == name.size();
}

// The naming pattern of `format`, and the labels it gives.
NameLabels MatchName(std::string_view name, SkeletonFormat format) {
  NameLabels r;
  int a = 0, s = 0;
  switch (format) {
    case SkeletonFormat::kKard:
      r.matches = PersonActivityName(name, 2, "_e", 2, "_realworld.txt", &a, &s);
      r.activity = Activity(kKardActivities, a);
      break;
    case SkeletonFormat::kFlorence:
      r.matches = PersonActivityName(name, 0, "_id", 0, ".txt", &a, &s);
      r.activity = Activity(kFlorenceActivities, a);
      break;
    case SkeletonFormat::kUtkinect:
      r.matches = PersonActivityName(name, 2, "_e", 2, ".txt", &a, &s);
      r.activity = Activity(kUtkinectActivities, a);
      break;
    case SkeletonFormat::kCad60:
      r.matches = name.size() > 4 && name.ends_with(".txt");
      return r;
    case SkeletonFormat::kHsm:
      r.matches = name.size() > 6 && name.ends_with(".jsonl");
      return r;
    case SkeletonFormat::kRosbag:
      r.matches = name.size() > 4 && name.ends_with(".bag");
      return r;
  }
  if (!r.matches) return NameLabels{};
  r.person = PersonName(s);
  r.activity_number = a;
  return r;
}

const char* PatternText(SkeletonFormat format) { return FormatInfo(format).pattern; }

struct LabelRow {
  std::string person, activity;
  long line = 0;
};

std::string Key(const fs::path& p) { return p.lexically_normal().string(); }

// The comma-separated fields of a line, each trimmed.
std::vector<std::string_view> SplitCommas(std::string_view s) {
  std::vector<std::string_view> f;
  size_t b = 0;
  while (true) {
    const size_t c = s.find(',', b);
    f.push_back(Trim(s.substr(b, c == std::string_view::npos ? c : c - b)));
    if (c == std::string_view::npos) return f;
    b = c + 1;
  }
}

// Rows of a labels CSV, keyed by Key(folder / file). `folder_files`: every regular file of the
// folder (by Key), to check that the rows name existing files; `is_data_file(key)`: whether a
// file may be labelled (it fits the format's pattern, or is the one file being loaded).
std::map<std::string, LabelRow> ReadLabels(
    const std::string& csv, const fs::path& folder, const std::set<std::string>& folder_files,
    SkeletonFormat format, const std::function<bool(const std::string&)>& is_data_file) {
  const std::string text = ReadTextFile(csv);
  std::map<std::string, LabelRow> rows;
  bool header = false;
  ForEachLine(text, [&](long line, std::string_view raw) {
    std::string_view s = Trim(raw);
    if (line == 1 && s.starts_with("\xEF\xBB\xBF")) s.remove_prefix(3);  // UTF-8 BOM (Excel)
    if (s.empty()) return;
    const std::vector<std::string_view> f = SplitCommas(s);
    if (!header) {
      HSM_CHECK(f.size() == 3 && f[0] == "file" && f[1] == "person" && f[2] == "activity",
                DataError, Where(csv, line), "the header must be `file,person,activity`, not ",
                Quoted(s));
      header = true;
      return;
    }
    HSM_CHECK(f.size() == 3, DataError, Where(csv, line), f.size(),
              " columns, expected 3 (file,person,activity)");
    HSM_CHECK(!f[0].empty(), DataError, Where(csv, line), "empty file name");
    HSM_CHECK(!f[1].empty(), DataError, Where(csv, line), "empty person for ", f[0]);
    HSM_CHECK(!f[2].empty(), DataError, Where(csv, line), "empty activity for ", f[0]);
    const fs::path file(f[0]);
    const std::string key = Key(file.is_absolute() ? file : folder / file);
    HSM_CHECK(folder_files.count(key), DataError, Where(csv, line), "file ", f[0],
              " does not exist in ", folder.string());
    HSM_CHECK(is_data_file(key), DataError, Where(csv, line), "file ", f[0], " is not a ",
              FormatName(format), " data file (expected names ", PatternText(format), ")");
    const auto [it, inserted] =
        rows.try_emplace(key, LabelRow{std::string(f[1]), std::string(f[2]), line});
    HSM_CHECK(inserted, DataError, Where(csv, line), "file ", f[0], " is named twice (also line ",
              it->second.line, ")");
  });
  HSM_CHECK(header, DataError, Where(csv), "empty file (expected the header file,person,activity)");
  return rows;
}

constexpr const char* kCad60LabelFile = "activityLabel.txt";

// An activity as the mappings name it: lower case, runs of other characters as one '_'
// ("cooking (chopping)" -> "cooking_chopping").
std::string SnakeCase(std::string_view s) {
  std::string out;
  bool gap = false;
  for (const char c : s) {
    const unsigned char u = static_cast<unsigned char>(c);
    if (std::isalnum(u)) {
      if (gap && !out.empty()) out += '_';
      out += static_cast<char>(std::tolower(u));
      gap = false;
    } else {
      gap = true;
    }
  }
  return out;
}

// The person of a CAD-60 data folder: "data<N>" (the distributed names) -> "person<N>", any
// other folder keeps its name.
std::string Cad60Person(const fs::path& dir) {
  const std::string name = dir.filename().string();
  if (name.size() > 4 && name.starts_with("data") &&
      std::all_of(name.begin() + 4, name.end(), [](char c) { return c >= '0' && c <= '9'; }))
    return "person" + name.substr(4);
  return name;
}

// CAD-60 as its authors distribute it: folders data1 ... data4, one person each, holding the
// recordings <id>.txt and activityLabel.txt, one line `id,activity name,...` per recording (more
// fields are ignored). Rows keyed by Key(file), as ReadLabels'. DataError naming the file and
// line for an empty id or activity, an id listed twice, or a recording that does not exist; and
// naming the folder for a data<N> folder with recordings but no activityLabel.txt.
std::map<std::string, LabelRow> ReadCad60ActivityLabels(const std::vector<fs::path>& label_files,
                                                        const std::vector<fs::path>& data_files,
                                                        const std::set<std::string>& files) {
  std::map<std::string, LabelRow> rows;
  std::set<std::string> labelled_dirs;
  for (const fs::path& lf : label_files) {
    const fs::path dir = lf.parent_path();
    labelled_dirs.insert(Key(dir));
    const std::string person = Cad60Person(dir);
    const std::string text = ReadTextFile(lf.string());
    const std::string where = lf.string();
    ForEachLine(text, [&](long line, std::string_view raw) {
      const std::string_view s = Trim(raw);
      if (s.empty()) return;
      const std::vector<std::string_view> f = SplitCommas(s);
      const std::string_view id = f[0];
      const std::string activity = f.size() > 1 ? SnakeCase(f[1]) : std::string();
      HSM_CHECK(!id.empty(), DataError, Where(where, line),
                "empty recording id (expected `id,activity`)");
      HSM_CHECK(!activity.empty(), DataError, Where(where, line), "no activity for recording ",
                Quoted(id), " (expected `id,activity`)");
      const std::string key = Key(dir / (std::string(id) + ".txt"));
      HSM_CHECK(files.count(key), DataError, Where(where, line), "recording ", id,
                ".txt does not exist in ", dir.string());
      const auto [it, inserted] = rows.try_emplace(key, LabelRow{person, activity, line});
      HSM_CHECK(inserted, DataError, Where(where, line), "recording ", id,
                " is listed twice (also line ", it->second.line, ")");
    });
  }
  for (const fs::path& f : data_files) {
    const fs::path dir = f.parent_path();
    const bool data_folder = Cad60Person(dir) != dir.filename().string();  // data<N>
    HSM_CHECK(!data_folder || labelled_dirs.count(Key(dir)), DataError, dir.string(),
              ": a CAD-60 data folder without its ", kCad60LabelFile,
              " (the recordings' activities; or give a labels CSV)");
  }
  return rows;
}

}  // namespace

SkeletonFormat ParseSkeletonFormat(std::string_view name) {
  for (const Format& f : kFormats)
    if (f.name == name) return f.format;
  throw UsageError("unknown skeleton format '" + std::string(name) +
                   "' (choices: cad60, kard, florence, utkinect, hsm, rosbag)");
}

std::string_view FormatName(SkeletonFormat f) { return FormatInfo(f).name; }

namespace {

// ReadSkeletonFile with a reusable text buffer.
std::vector<SkeletonSequence> ReadFile(const std::string& path, SkeletonFormat format,
                                       const SkeletonReadOptions& opt, SkeletonReadStats* stats,
                                       std::string* buffer) {
  const double fps = Fps(opt, path);  // (checked for every format, used by the line formats)
  if (format == SkeletonFormat::kRosbag) return ReadBagSkeletons(path, stats);
  ReadWholeFile(path, buffer);
  const std::string& text = *buffer;
  if (format == SkeletonFormat::kHsm) return ReadHsm(path, text, stats);
  std::vector<SkeletonSequence> out;  // (not `return {seq}`: that would copy the frames)
  switch (format) {
    case SkeletonFormat::kCad60:
      out.push_back(ReadCad60(path, text, fps, stats));
      break;
    case SkeletonFormat::kKard:
      out.push_back(ReadJointLines(path, text, kKardLayout, fps, stats));
      break;
    case SkeletonFormat::kFlorence:
      out.push_back(ReadJointLines(path, text, kFlorenceLayout, fps, stats));
      break;
    case SkeletonFormat::kUtkinect:
      out.push_back(ReadJointLines(path, text, kUtkinectLayout, fps, stats));
      break;
    case SkeletonFormat::kHsm:
    case SkeletonFormat::kRosbag:
      break;
  }
  return out;
}

}  // namespace

std::vector<SkeletonSequence> ReadSkeletonFile(const std::string& path, SkeletonFormat format,
                                               const SkeletonReadOptions& opt,
                                               SkeletonReadStats* stats) {
  std::string buffer;
  return ReadFile(path, format, opt, stats, &buffer);
}

SkeletonDataset LoadSkeletonDataset(const std::string& path, SkeletonFormat format,
                                    const std::string& labels_csv, const SkeletonReadOptions& opt) {
  Fps(opt, path);  // option errors first
  std::error_code ec;
  const fs::file_status st = fs::status(path, ec);
  HSM_CHECK(!ec && fs::exists(st), IoError, path, ": no such file or folder");
  const bool is_dir = fs::is_directory(st);
  const fs::path folder = is_dir ? fs::path(path) : fs::path(DirName(path));

  // Every regular file (for the labels' existence checks), and the data files: for a folder,
  // those below it (sub-folders too) whose name fits the format, in order of their path; CAD-60's
  // activityLabel.txt files are labels, not recordings.
  std::set<std::string> folder_files;
  std::vector<fs::path> data_files, cad60_label_files;
  auto visit = [&](const fs::path& p) {
    folder_files.insert(Key(p));
    const std::string name = p.filename().string();
    if (format == SkeletonFormat::kCad60 && name == kCad60LabelFile)
      cad60_label_files.push_back(p);  // also beside a single recording
    else if (is_dir && MatchName(name, format).matches)
      data_files.push_back(p);
  };
  if (is_dir) {
    for (auto it = fs::recursive_directory_iterator(
             folder, fs::directory_options::skip_permission_denied, ec);
         !ec && it != fs::recursive_directory_iterator(); it.increment(ec)) {
      std::error_code ec2;
      if (it->is_regular_file(ec2)) visit(it->path());
    }
  } else {
    for (const auto& e : fs::directory_iterator(folder, ec)) {
      std::error_code ec2;
      if (e.is_regular_file(ec2)) visit(e.path());
    }
  }
  HSM_CHECK(!ec, IoError, folder.string(), ": cannot list folder: ", ec.message());
  if (!is_dir) {
    HSM_CHECK(fs::is_regular_file(st), IoError, path, ": not a regular file or folder");
    data_files.push_back(fs::path(path));
  }
  std::sort(data_files.begin(), data_files.end());  // all below `folder`: by relative path
  std::sort(cad60_label_files.begin(), cad60_label_files.end());
  HSM_CHECK(!data_files.empty(), DataError, path, ": no ", FormatName(format),
            " data files (expected names ", PatternText(format), ")");
  HSM_CHECK(format != SkeletonFormat::kCad60 || !labels_csv.empty() || !cad60_label_files.empty(),
            ConfigError, Where(path),
            "CAD-60 file names carry no person or activity: give a labels CSV "
            "(file,person,activity), or the folder of CAD-60's own data1 ... data4 with their ",
            kCad60LabelFile);

  std::map<std::string, LabelRow> labels;
  const bool labelled = !labels_csv.empty() || format == SkeletonFormat::kCad60;
  const std::string label_source =
      !labels_csv.empty() ? "the labels CSV " + labels_csv : std::string(kCad60LabelFile);
  if (!labels_csv.empty()) {
    const std::string single = is_dir ? "" : Key(data_files.front());
    labels = ReadLabels(labels_csv, folder, folder_files, format, [&](const std::string& key) {
      return key == single || MatchName(fs::path(key).filename().string(), format).matches;
    });
  } else if (format == SkeletonFormat::kCad60) {
    labels = ReadCad60ActivityLabels(cad60_label_files, data_files, folder_files);
  }

  SkeletonDataset ds;
  ds.sequences.reserve(data_files.size());
  std::unordered_map<std::string, std::string> ids;  // id -> source
  std::string buffer;
  for (const fs::path& file : data_files) {
    const std::string fpath = file.string();
    const std::string name = file.filename().string();
    const LabelRow* row = nullptr;
    if (labelled) {
      const auto it = labels.find(Key(file));
      if (it == labels.end()) {
        ds.stats.warnings.push_back(fpath + ": skipped: no row in " + label_source);
        continue;
      }
      row = &it->second;
    }
    const NameLabels nl = MatchName(name, format);
    const bool tracks = format == SkeletonFormat::kHsm || format == SkeletonFormat::kRosbag;
    if (!nl.matches && !row && !tracks)
      ds.stats.warnings.push_back(fpath + ": the name does not fit " + PatternText(format) +
                                  ": person and activity unknown");
    if (nl.matches && !row && !tracks && format != SkeletonFormat::kCad60)
      HSM_CHECK(!nl.activity.empty(), DataError, Where(fpath), "activity number ",
                nl.activity_number, " is not in the ", FormatName(format),
                " table (give it in a labels CSV)");
    std::vector<SkeletonSequence> seqs = ReadFile(fpath, format, opt, &ds.stats, &buffer);
    for (auto& s : seqs) {
      if (row) {
        s.person = row->person;
        s.activity = row->activity;
      } else if (nl.matches && !tracks) {
        s.person = nl.person;
        s.activity = nl.activity;
      }
      const auto [it, inserted] = ids.try_emplace(s.id, fpath);
      HSM_CHECK(inserted, DataError, Where(fpath), "sequence id '", s.id, "' also comes from ",
                it->second, " (ids must be unique within a data set)");
      ds.sequences.push_back(std::move(s));
    }
  }
  HSM_CHECK(!ds.sequences.empty(), DataError, path, ": no ", FormatName(format),
            " data files left: every file was skipped (no row in ", label_source, ")");
  return ds;
}

void WriteSkeletonLog(const std::string& path, const std::vector<SkeletonSequence>& sequences) {
  Json h = JsonHeader("skeletons", kHsmVersion);
  h["units"] = "mm";
  h["joints"] = JointNamesJson();
  std::string out = h.dump();
  out += '\n';
  std::set<std::string> ids;
  for (size_t si = 0; si < sequences.size(); ++si) {
    const SkeletonSequence& s = sequences[si];
    const std::string what = internal::Concat(path, ": sequence ", si, " ('", s.id, "')");
    HSM_CHECK(!s.id.empty(), DataError, what, ": empty id (the log's track id)");
    HSM_CHECK(ids.insert(s.id).second, DataError, what, ": duplicate id");
    HSM_CHECK(!s.frames.empty(), DataError, what, ": no frames");
    HSM_CHECK(s.time_s.size() == s.frames.size(), DataError, what, ": ", s.time_s.size(),
              " times for ", s.frames.size(), " frames");
    HSM_CHECK(s.frame_number.empty() || s.frame_number.size() == s.frames.size(), DataError, what,
              ": ", s.frame_number.size(), " frame numbers for ", s.frames.size(), " frames");
    std::string prefix = ",\"track\":";
    AppendJsonString(&prefix, s.id, what);
    std::string suffix;
    if (!s.person.empty()) {
      suffix += ",\"person\":";
      AppendJsonString(&suffix, s.person, what);
    }
    if (!s.activity.empty()) {
      suffix += ",\"activity\":";
      AppendJsonString(&suffix, s.activity, what);
    }
    suffix += "}\n";
    double last_t = -std::numeric_limits<double>::infinity();
    for (size_t i = 0; i < s.frames.size(); ++i) {
      const double t = s.t0_s + s.time_s[i];
      HSM_CHECK(std::isfinite(t), DataError, what, ", frame ", i, ": time is not finite");
      HSM_CHECK(t >= last_t, DataError, what, ", frame ", i, ": time ", s.time_s[i],
                " s goes backwards");
      last_t = t;
      const long frame = s.frame_number.empty() ? static_cast<long>(i) : s.frame_number[i];
      HSM_CHECK(frame >= 0, DataError, what, ", frame ", i, ": negative frame number ", frame);
      out += "{\"t\":";
      AppendDouble(&out, t);
      out += prefix;
      out += ",\"frame\":";
      out += std::to_string(frame);
      out += ",\"joints\":[";
      const Skeleton& sk = s.frames[i];
      for (int k = 0; k < kJointCount; ++k) {
        const Eigen::Vector3d& p = sk.position_mm[static_cast<size_t>(k)];
        const float c = sk.confidence[static_cast<size_t>(k)];
        HSM_CHECK(p.allFinite(), DataError, what, ", frame ", i, ": ",
                  geometry::JointName(static_cast<Joint>(k)), " position is not finite");
        HSM_CHECK(c >= 0 && c <= 1, DataError, what, ", frame ", i, ": ",
                  geometry::JointName(static_cast<Joint>(k)), " confidence ", c,
                  " is not in [0, 1]");
        out += k ? ",[" : "[";
        AppendDouble(&out, p.x());
        out += ',';
        AppendDouble(&out, p.y());
        out += ',';
        AppendDouble(&out, p.z());
        out += ',';
        AppendDouble(&out, static_cast<double>(c));
        out += ']';
      }
      out += ']';
      out += suffix;
    }
  }
  AtomicWriteFile(path, out);
}

}  // namespace hsm::io
