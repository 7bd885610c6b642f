#include "hsm/io/observation_log.h"

#include <fcntl.h>
#include <unistd.h>

#include <array>
#include <cerrno>
#include <cmath>
#include <cstring>
#include <initializer_list>
#include <numbers>
#include <string_view>
#include <utility>

#include "hsm/core/error.h"

namespace hsm::io {
namespace {

// Error prefix for `field` of the record at `where` ("path:line: "): "path:line: field: ".
std::string At(const std::string& where, const std::string& field) {
  return field.empty() ? where : where + field + ": ";
}

std::string Sub(const std::string& field, const std::string& key) {
  return field.empty() ? key : field + "." + key;
}

std::string Indexed(const std::string& field, size_t i) {
  return field + "[" + std::to_string(i) + "]";
}

std::string JoinNames(const std::vector<std::string>& names) {
  std::string all;
  for (const auto& n : names) all += (all.empty() ? "" : ", ") + n;
  return all;
}

// Throws unless `j` is an object whose keys are all in `allowed`.
void CheckObject(const Json& j, std::initializer_list<std::string_view> allowed,
                 const std::string& where, const std::string& field) {
  HSM_CHECK(j.is_object(), DataError, At(where, field), "expected a JSON object, found ",
            j.type_name());
  for (const auto& item : j.items()) {
    bool known = false;
    for (std::string_view a : allowed) known = known || item.key() == a;
    if (!known) {
      std::string all;
      for (std::string_view a : allowed) all += (all.empty() ? "" : ", ") + std::string(a);
      throw DataError(At(where, field) + "unknown key '" + item.key() + "' (known" +
                      (field.empty() ? "" : " here") + ": " + all + ")");
    }
  }
}

double FiniteNumber(const Json& j, const std::string& where, const std::string& field) {
  HSM_CHECK(j.is_number(), DataError, At(where, field), "must be a number, found ", j.type_name());
  const double v = j.get<double>();
  HSM_CHECK(std::isfinite(v), DataError, At(where, field), "must be finite");
  return v;
}

// Required number obj[key].
double RequiredNumber(const Json& obj, const char* key, const std::string& where,
                      const std::string& field) {
  const auto it = obj.find(key);
  HSM_CHECK(it != obj.end(), DataError, At(where, field), "missing key '", key, "'");
  return FiniteNumber(*it, where, Sub(field, key));
}

std::string String(const Json& j, const std::string& where, const std::string& field) {
  HSM_CHECK(j.is_string(), DataError, At(where, field), "must be a string, found ", j.type_name());
  return j.get<std::string>();
}

// The evidence terms of `j` as written (dist as read, not normalised); CheckRecord checks their
// values.
std::vector<EvidenceTerm> ParseEvidence(const Json& j, const std::string& where,
                                        const std::string& field) {
  HSM_CHECK(j.is_array(), DataError, At(where, field), "must be an array, found ", j.type_name());
  std::vector<EvidenceTerm> terms;
  terms.reserve(j.size());
  for (size_t i = 0; i < j.size(); ++i) {
    const Json& e = j[i];
    const std::string f = Indexed(field, i);
    CheckObject(e, {"source", "dist", "value"}, where, f);
    EvidenceTerm term;
    const auto src = e.find("source");
    HSM_CHECK(src != e.end(), DataError, At(where, f), "missing key 'source'");
    term.source = String(*src, where, Sub(f, "source"));
    if (const auto d = e.find("dist"); d != e.end()) {
      const std::string fd = Sub(f, "dist");
      HSM_CHECK(d->is_array(), DataError, At(where, fd), "must be an array of numbers, found ",
                d->type_name());
      Distribution p;
      p.reserve(d->size());
      for (size_t k = 0; k < d->size(); ++k) {
        const Json& v = (*d)[k];
        HSM_CHECK(v.is_number(), DataError, At(where, fd), "value ", k, " must be a number, found ",
                  v.type_name());
        p.push_back(v.get<double>());
      }
      term.dist = std::move(p);
    }
    if (const auto v = e.find("value"); v != e.end())
      term.value = FiniteNumber(*v, where, Sub(f, "value"));
    terms.push_back(std::move(term));
  }
  return terms;
}

void CheckTerms(const std::vector<EvidenceTerm>& terms, const LabelSet& labels, double tolerance,
                const std::string& where, const std::string& field) {
  for (size_t i = 0; i < terms.size(); ++i) {
    const EvidenceTerm& term = terms[i];
    const std::string f = Indexed(field, i);
    HSM_CHECK(!term.source.empty(), DataError, At(where, Sub(f, "source")), "must not be empty");
    if (term.dist) {
      const std::string fd = Sub(f, "dist");
      HSM_CHECK(static_cast<int>(term.dist->size()) == labels.size(), DataError, At(where, fd),
                "has ", term.dist->size(), " values, expected ", labels.size(), " (one per label)");
      CheckDistribution(*term.dist, tolerance, At(where, fd));
    }
    HSM_CHECK(!term.value || std::isfinite(*term.value), DataError, At(where, Sub(f, "value")),
              "must be finite");
    HSM_CHECK(term.dist || term.value, DataError, At(where, f), "needs 'dist' and/or 'value'");
  }
}

void CheckFinite(double v, const std::string& where, const std::string& field) {
  HSM_CHECK(std::isfinite(v), DataError, At(where, field), "must be finite");
}

// The value rules of a record, shared by the reader (on what it parsed) and the writer (on what
// it is given), so that whatever is written reads back. `where`: the "path:line: " prefix.
void CheckRecord(const Observation& o, const LabelSet& labels, double tolerance,
                 const std::string& where) {
  CheckFinite(o.t, where, "t");
  HSM_CHECK(o.place.has_value() != o.pose.has_value(), DataError, where,
            o.place ? "has both 'place' and 'pose' (expected exactly one)"
                    : "needs exactly one of 'place' (a cell) or 'pose' (a camera view)");
  auto check_truth = [&](const std::optional<std::string>& truth, const std::string& field) {
    if (truth) labels.Index(*truth, At(where, field));  // DataError for an unknown label
  };
  if (o.place) {
    HSM_CHECK(!o.place->empty(), DataError, At(where, "place"), "must not be empty");
    HSM_CHECK(o.people.empty(), DataError, At(where, "people"),
              "is only allowed with 'pose', not with 'place'");
    CheckTerms(o.evidence, labels, tolerance, where, "evidence");
    check_truth(o.truth, "truth");
    return;
  }
  CheckFinite(o.pose->x, where, "pose.x");
  CheckFinite(o.pose->y, where, "pose.y");
  CheckFinite(o.pose->theta, where, "pose.theta");
  // A little slack above 2 pi for hand-written logs ("6.2831853072").
  HSM_CHECK(o.fov_rad > 0 && o.fov_rad <= 2 * std::numbers::pi + 1e-9, DataError,
            At(where, "fov.angle"), o.fov_rad, " is not in (0, 2 pi]");
  HSM_CHECK(o.range_m > 0 && std::isfinite(o.range_m), DataError, At(where, "fov.range"), o.range_m,
            " must be > 0");
  HSM_CHECK(o.evidence.empty(), DataError, At(where, "evidence"),
            "is only allowed with 'place'; with 'pose' evidence belongs to 'people'");
  HSM_CHECK(!o.truth, DataError, At(where, "truth"),
            "is only allowed with 'place'; with 'pose' truth belongs to 'people'");
  for (size_t i = 0; i < o.people.size(); ++i) {
    const PersonObservation& p = o.people[i];
    const std::string f = Indexed("people", i);
    CheckFinite(p.x, where, Sub(f, "x"));
    CheckFinite(p.y, where, Sub(f, "y"));
    if (p.theta) CheckFinite(*p.theta, where, Sub(f, "theta"));
    CheckTerms(p.evidence, labels, tolerance, where, Sub(f, "evidence"));
    check_truth(p.truth, Sub(f, "truth"));
  }
}

// Distributions as the reader hands them on: normalised.
void NormaliseTerms(std::vector<EvidenceTerm>* terms) {
  for (EvidenceTerm& t : *terms)
    if (t.dist) Normalize(*t.dist);
}

// Checks one record against the schema; `where` is the "path:line: " prefix of its messages.
Observation ParseRecord(const Json& j, const LabelSet& labels, double tolerance,
                        const std::string& where) {
  CheckObject(j, {"t", "robot", "place", "pose", "fov", "evidence", "people", "truth"}, where, "");
  Observation o;
  o.t = RequiredNumber(j, "t", where, "");
  if (const auto it = j.find("robot"); it != j.end()) o.robot = String(*it, where, "robot");

  const auto place = j.find("place");
  const auto pose = j.find("pose");
  const auto fov = j.find("fov");
  const auto evidence = j.find("evidence");
  const auto people = j.find("people");
  const auto truth = j.find("truth");
  if (place != j.end()) o.place = String(*place, where, "place");
  if (evidence != j.end()) o.evidence = ParseEvidence(*evidence, where, "evidence");
  if (truth != j.end()) o.truth = String(*truth, where, "truth");
  if (place != j.end() && pose == j.end()) {
    HSM_CHECK(fov == j.end(), DataError, At(where, "fov"),
              "is only allowed with 'pose', not with 'place'");
    HSM_CHECK(people == j.end(), DataError, At(where, "people"),
              "is only allowed with 'pose', not with 'place'");
  }
  if (pose != j.end()) {
    CheckObject(*pose, {"x", "y", "theta"}, where, "pose");
    geometry::Pose2 p;
    p.x = RequiredNumber(*pose, "x", where, "pose");
    p.y = RequiredNumber(*pose, "y", where, "pose");
    p.theta = RequiredNumber(*pose, "theta", where, "pose");
    o.pose = p;
    HSM_CHECK(place != j.end() || fov != j.end(), DataError, where,
              "'pose' needs 'fov' ({\"angle\": radians, \"range\": metres})");
    if (fov != j.end()) {
      CheckObject(*fov, {"angle", "range"}, where, "fov");
      o.fov_rad = RequiredNumber(*fov, "angle", where, "fov");
      o.range_m = RequiredNumber(*fov, "range", where, "fov");
    }
    HSM_CHECK(place != j.end() || evidence == j.end(), DataError, At(where, "evidence"),
              "is only allowed with 'place'; with 'pose' evidence belongs to 'people'");
    HSM_CHECK(place != j.end() || truth == j.end(), DataError, At(where, "truth"),
              "is only allowed with 'place'; with 'pose' truth belongs to 'people'");
    if (people != j.end()) {
      HSM_CHECK(people->is_array(), DataError, At(where, "people"), "must be an array, found ",
                people->type_name());
      o.people.reserve(people->size());
      for (size_t i = 0; i < people->size(); ++i) {
        const Json& pj = (*people)[i];
        const std::string f = Indexed("people", i);
        CheckObject(pj, {"id", "x", "y", "theta", "evidence", "truth"}, where, f);
        PersonObservation person;
        if (const auto it = pj.find("id"); it != pj.end())
          person.id = String(*it, where, Sub(f, "id"));
        person.x = RequiredNumber(pj, "x", where, f);
        person.y = RequiredNumber(pj, "y", where, f);
        if (const auto it = pj.find("theta"); it != pj.end())
          person.theta = FiniteNumber(*it, where, Sub(f, "theta"));
        if (const auto it = pj.find("evidence"); it != pj.end())
          person.evidence = ParseEvidence(*it, where, Sub(f, "evidence"));
        if (const auto it = pj.find("truth"); it != pj.end())
          person.truth = String(*it, where, Sub(f, "truth"));
        o.people.push_back(std::move(person));
      }
    }
  }
  CheckRecord(o, labels, tolerance, where);
  NormaliseTerms(&o.evidence);
  for (PersonObservation& p : o.people) NormaliseTerms(&p.evidence);
  return o;
}

Json EvidenceToJson(const std::vector<EvidenceTerm>& terms) {
  Json a = Json::array();
  for (const auto& e : terms) {
    Json j = {{"source", e.source}};
    if (e.dist) j["dist"] = *e.dist;
    if (e.value) j["value"] = *e.value;
    a.push_back(std::move(j));
  }
  return a;
}

}  // namespace

// ---- Reader -------------------------------------------------------------------------------

ObservationLogReader::ObservationLogReader(const std::string& path, const LabelSet& labels,
                                           ObservationLogOptions options)
    : path_(path), labels_(labels), options_(options) {
  HSM_CHECK(options_.sum_tolerance >= 0, ConfigError, path_,
            ": observation log sum tolerance must be >= 0, not ", options_.sum_tolerance);
  in_.open(path_, std::ios::binary);
  HSM_CHECK(in_.is_open(), IoError, path_, ": cannot open: ", std::strerror(errno));
}

Observation ObservationLogReader::Parse(const Json& j, long line) const {
  Observation o = ParseRecord(j, labels_, options_.sum_tolerance, Where(path_, line));
  o.line = line;
  return o;
}

void ObservationLogReader::ParseHeader(const Json& j, long line) {
  const std::string where = Where(path_, line);
  CheckObject(j, {"format", "version", "hsm_version", "labels"}, where, "header");
  CheckJsonFormat(j, "observations", 1, path_ + ":" + std::to_string(line));
  if (const auto it = j.find("hsm_version"); it != j.end()) String(*it, where, "hsm_version");
  const auto it = j.find("labels");
  if (it == j.end()) return;
  HSM_CHECK(it->is_array(), DataError, At(where, "labels"), "must be an array of label names");
  std::vector<std::string> names;
  for (const auto& n : *it) names.push_back(String(n, where, "labels"));
  HSM_CHECK(names == labels_.names(), DataError, At(where, "labels"), "the log's labels (",
            JoinNames(names), ") differ from the expected labels (", JoinNames(labels_.names()),
            ")");
  header_labels_ = std::move(names);
}

bool ObservationLogReader::Next(Observation* out) {
  std::string s;
  while (std::getline(in_, s)) {
    ++line_;
    if (s.find_first_not_of(" \t\r") == std::string::npos) continue;  // blank line
    const Json j = ParseJsonLine(s, Where(path_, line_));
    if (!seen_first_) {
      seen_first_ = true;
      if (j.is_object() && j.contains("format")) {
        ParseHeader(j, line_);
        continue;
      }
    }
    Observation o = Parse(j, line_);
    HSM_CHECK(o.t >= last_t_, DataError, Where(path_, line_), "t = ", o.t, " goes backwards (line ",
              last_t_line_, " has t = ", last_t_, "; timestamps must not decrease)");
    last_t_ = o.t;
    last_t_line_ = line_;
    *out = std::move(o);
    return true;
  }
  HSM_CHECK(!in_.bad(), IoError, path_, ":", line_ + 1, ": read error");
  return false;
}

std::vector<Observation> ReadObservationLog(const std::string& path, const LabelSet& labels,
                                            ObservationLogOptions options) {
  ObservationLogReader reader(path, labels, options);
  std::vector<Observation> all;
  Observation o;
  while (reader.Next(&o)) all.push_back(std::move(o));
  return all;
}

// ---- Writer -------------------------------------------------------------------------------

Json ObservationToJson(const Observation& o) {
  Json j = {{"t", o.t}};
  if (!o.robot.empty()) j["robot"] = o.robot;
  if (o.place) j["place"] = *o.place;
  if (o.pose) {
    j["pose"] = {{"x", o.pose->x}, {"y", o.pose->y}, {"theta", o.pose->theta}};
    j["fov"] = {{"angle", o.fov_rad}, {"range", o.range_m}};
  }
  if (!o.evidence.empty()) j["evidence"] = EvidenceToJson(o.evidence);
  if (!o.people.empty()) {
    Json a = Json::array();
    for (const auto& p : o.people) {
      Json pj = {{"x", p.x}, {"y", p.y}};
      if (!p.id.empty()) pj["id"] = p.id;
      if (p.theta) pj["theta"] = *p.theta;
      if (!p.evidence.empty()) pj["evidence"] = EvidenceToJson(p.evidence);
      if (p.truth) pj["truth"] = *p.truth;
      a.push_back(std::move(pj));
    }
    j["people"] = std::move(a);
  }
  if (o.truth) j["truth"] = *o.truth;
  return j;
}

namespace {

// ---- Direct serialisation: the bytes ObservationToJson(o).dump() gives, without building the
// JSON document (keys in nlohmann's sorted order, numbers through its own shortest
// round-trip formatting).

void AppendNumber(double v, std::string* out) {
  std::array<char, 64> buf;
  char* end = nlohmann::detail::to_chars(buf.data(), buf.data() + buf.size(), v);
  out->append(buf.data(), end);
}

void AppendString(const std::string& s, std::string* out) {
  bool plain = true;
  for (const char c : s) {
    const auto u = static_cast<unsigned char>(c);
    plain = plain && u >= 0x20 && u < 0x7f && c != '"' && c != '\\';
  }
  if (plain) {
    *out += '"';
    *out += s;
    *out += '"';
  } else {
    *out += Json(s).dump();  // escapes, and rejects invalid UTF-8, as dump() does
  }
}

void AppendTerms(const std::vector<EvidenceTerm>& terms, std::string* out) {
  *out += '[';
  for (size_t i = 0; i < terms.size(); ++i) {
    const EvidenceTerm& e = terms[i];
    if (i) *out += ',';
    *out += '{';
    if (e.dist) {
      *out += "\"dist\":[";
      for (size_t k = 0; k < e.dist->size(); ++k) {
        if (k) *out += ',';
        AppendNumber((*e.dist)[k], out);
      }
      *out += "],";
    }
    *out += "\"source\":";
    AppendString(e.source, out);
    if (e.value) {
      *out += ",\"value\":";
      AppendNumber(*e.value, out);
    }
    *out += '}';
  }
  *out += ']';
}

// Keys sorted: evidence, fov, people, place, pose, robot, t, truth (as ObservationToJson).
void AppendRecord(const Observation& o, std::string* out) {
  out->clear();
  *out += '{';
  bool first = true;
  auto key = [&](const char* k) {
    if (!first) *out += ',';
    first = false;
    *out += '"';
    *out += k;
    *out += "\":";
  };
  if (!o.evidence.empty()) {
    key("evidence");
    AppendTerms(o.evidence, out);
  }
  if (o.pose) {
    key("fov");
    *out += "{\"angle\":";
    AppendNumber(o.fov_rad, out);
    *out += ",\"range\":";
    AppendNumber(o.range_m, out);
    *out += '}';
  }
  if (!o.people.empty()) {
    key("people");
    *out += '[';
    for (size_t i = 0; i < o.people.size(); ++i) {
      const PersonObservation& p = o.people[i];
      if (i) *out += ',';
      *out += '{';
      if (!p.evidence.empty()) {
        *out += "\"evidence\":";
        AppendTerms(p.evidence, out);
        *out += ',';
      }
      if (!p.id.empty()) {
        *out += "\"id\":";
        AppendString(p.id, out);
        *out += ',';
      }
      if (p.theta) {
        *out += "\"theta\":";
        AppendNumber(*p.theta, out);
        *out += ',';
      }
      if (p.truth) {
        *out += "\"truth\":";
        AppendString(*p.truth, out);
        *out += ',';
      }
      *out += "\"x\":";
      AppendNumber(p.x, out);
      *out += ",\"y\":";
      AppendNumber(p.y, out);
      *out += '}';
    }
    *out += ']';
  }
  if (o.place) {
    key("place");
    AppendString(*o.place, out);
  }
  if (o.pose) {
    key("pose");
    *out += "{\"theta\":";
    AppendNumber(o.pose->theta, out);
    *out += ",\"x\":";
    AppendNumber(o.pose->x, out);
    *out += ",\"y\":";
    AppendNumber(o.pose->y, out);
    *out += '}';
  }
  if (!o.robot.empty()) {
    key("robot");
    AppendString(o.robot, out);
  }
  key("t");
  AppendNumber(o.t, out);
  if (o.truth) {
    key("truth");
    AppendString(*o.truth, out);
  }
  *out += '}';
}

}  // namespace

ObservationLogWriter::ObservationLogWriter(const std::string& path, const LabelSet& labels)
    : labels_(labels), out_(path) {
  Json h = JsonHeader("observations", 1);
  h["labels"] = labels_.names();
  out_.Write(h.dump());
  out_.Write("\n");
}

ObservationLogWriter::~ObservationLogWriter() = default;

namespace {

// Everything of a record but its time (and source line).
bool SameButTime(const Observation& a, const Observation& b) {
  return a.robot == b.robot && a.place == b.place && a.pose == b.pose && a.fov_rad == b.fov_rad &&
         a.range_m == b.range_m && a.evidence == b.evidence && a.people == b.people &&
         a.truth == b.truth;
}

}  // namespace

void ObservationLogWriter::Write(const Observation& o) {
  HSM_CHECK(!out_.closed(), IoError, out_.path(), ": Write() after Close()");
  const long n = records_ + 1;
  const auto where = [&] {
    return out_.path() + ": record " + std::to_string(n) + " (line " + std::to_string(n + 1) +
           "): ";
  };
  // A repeat of the last record but for t: that record passed the reader's checks, so only t
  // needs them. Its line ends in ',"t":<t>}' when no later key follows (records without truth).
  const std::string tail = ",\"t\":" + last_t_text_ + "}";
  const bool repeated = records_ > 0 && SameButTime(o, last_) && last_line_.size() > tail.size() &&
                        last_line_.ends_with(tail);
  if (repeated) {
    HSM_CHECK(std::isfinite(o.t), DataError, where(), "t must be a finite number, got ", o.t);
  } else {
    // The reader's value rules, so that what we write always reads back; the record's prefix
    // is only built for a message.
    try {
      CheckRecord(o, labels_, ObservationLogOptions{}.sum_tolerance, "");
    } catch (const DataError& e) {
      throw DataError(where() + e.what());
    }
  }
  HSM_CHECK(records_ == 0 || o.t >= last_.t, DataError, where(), "t = ", o.t,
            " goes backwards (previous record has t = ", last_.t, ")");
  // Checked: now the record is written.
  last_t_text_.clear();
  AppendNumber(o.t, &last_t_text_);
  if (repeated) {
    last_line_.resize(last_line_.size() - tail.size());
    last_line_ += ",\"t\":";
    last_line_ += last_t_text_;
    last_line_ += '}';
    last_.t = o.t;
  } else {
    AppendRecord(o, &last_line_);
    last_ = o;
  }
  records_ = n;
  out_.Write(last_line_);
  out_.Write("\n");
}

void ObservationLogWriter::Close() { out_.Close(); }

}  // namespace hsm::io
