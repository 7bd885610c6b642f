#include "hsm/eval/group_eval.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <functional>
#include <numbers>
#include <set>

#include "hsm/core/distribution.h"
#include "hsm/core/error.h"
#include "hsm/eval/report.h"
#include "hsm/geometry/pose.h"
#include "hsm/learn/parallel.h"

namespace hsm::eval {
namespace {

using perception::GroupDetectionOptions;
using perception::GroupMethod;
using perception::Groups;

constexpr double kMatchTolerance = 1e-9;

std::vector<int> Sorted(std::vector<int> v) {
  std::sort(v.begin(), v.end());
  return v;
}

Json CountsJson(const GroupCounts& c) {
  return {{"tp", c.tp},           {"fp", c.fp},  {"fn", c.fn}, {"precision", c.Precision()},
          {"recall", c.Recall()}, {"f1", c.F1()}};
}

// The cross-validation objective of one set's score.
double SetObjective(const GroupScore& s) { return 0.5 * (s.loose.F1() + s.strict.F1()); }

}  // namespace

double GroupCounts::Precision() const {
  return tp + fp == 0 ? 1.0 : static_cast<double>(tp) / static_cast<double>(tp + fp);
}
double GroupCounts::Recall() const {
  return tp + fn == 0 ? 1.0 : static_cast<double>(tp) / static_cast<double>(tp + fn);
}
double GroupCounts::F1() const {
  const double p = Precision(), r = Recall();
  return p + r == 0 ? 0.0 : 2 * p * r / (p + r);
}
GroupCounts& GroupCounts::operator+=(const GroupCounts& o) {
  tp += o.tp;
  fp += o.fp;
  fn += o.fn;
  return *this;
}

GroupScore& GroupScore::operator+=(const GroupScore& o) {
  loose += o.loose;
  strict += o.strict;
  return *this;
}
Json GroupScore::ToJson() const {
  return {{"t2_3", CountsJson(loose)}, {"t1", CountsJson(strict)}};
}

bool GroupsMatch(const std::vector<int>& detected, const std::vector<int>& truth,
                 double threshold) {
  if (detected.empty() || truth.empty()) return false;
  const std::vector<int> a = Sorted(detected), b = Sorted(truth);
  std::vector<int> common;
  std::set_intersection(a.begin(), a.end(), b.begin(), b.end(), std::back_inserter(common));
  const double ratio =
      static_cast<double>(common.size()) / static_cast<double>(std::max(a.size(), b.size()));
  return ratio >= threshold - kMatchTolerance;
}

GroupCounts MatchGroups(const Groups& detected, const Groups& truth, double threshold) {
  HSM_CHECK(std::isfinite(threshold) && threshold > 0 && threshold <= 1, ConfigError,
            "group match threshold must be in (0, 1], got ", threshold);
  std::vector<const std::vector<int>*> det, gt;
  for (const auto& g : detected)
    if (g.size() >= 2) det.push_back(&g);
  for (const auto& g : truth)
    if (g.size() >= 2) gt.push_back(&g);
  const size_t nd = det.size(), ng = gt.size();
  std::vector<std::vector<int>> adj(nd);
  for (size_t i = 0; i < nd; ++i)
    for (size_t j = 0; j < ng; ++j)
      if (GroupsMatch(*det[i], *gt[j], threshold)) adj[i].push_back(static_cast<int>(j));
  // Maximum bipartite matching (augmenting paths; frames hold a handful of groups).
  std::vector<int> match_of_gt(ng, -1);
  std::function<bool(int, std::vector<char>&)> augment = [&](int i, std::vector<char>& seen) {
    for (int j : adj[i]) {
      if (seen[j]) continue;
      seen[j] = 1;
      if (match_of_gt[j] < 0 || augment(match_of_gt[j], seen)) {
        match_of_gt[j] = i;
        return true;
      }
    }
    return false;
  };
  long matched = 0;
  for (size_t i = 0; i < nd; ++i) {
    std::vector<char> seen(ng, 0);
    if (augment(static_cast<int>(i), seen)) ++matched;
  }
  GroupCounts c;
  c.tp = matched;
  c.fp = static_cast<long>(nd) - matched;
  c.fn = static_cast<long>(ng) - matched;
  return c;
}

GroupScore ScoreFrame(const Groups& detected, const Groups& truth) {
  GroupScore s;
  s.loose = MatchGroups(detected, truth, kGroupLooseThreshold);
  s.strict = MatchGroups(detected, truth, kGroupStrictThreshold);
  return s;
}

GroupScore EvaluateGroupSequence(const io::GroupSequence& seq,
                                 const GroupDetectionOptions& options) {
  options.Check();
  // Frames after the last annotated one cannot change the score (detection is causal).
  long last = -1;
  for (size_t k = 0; k < seq.frames.size(); ++k)
    if (seq.frames[k].annotated) last = static_cast<long>(k);
  const std::vector<Groups> detected = perception::DetectGroupsSequence(seq, options, last + 1);
  GroupScore total;
  for (long k = 0; k <= last; ++k)
    if (seq.frames[k].annotated) total += ScoreFrame(detected[k], seq.frames[k].groups);
  return total;
}

std::vector<GroupSet> GroupSetsOf(std::vector<io::GroupSequence> sequences) {
  std::vector<GroupSet> sets;
  for (auto& s : sequences) {
    const std::string set = s.name.substr(0, s.name.find('/'));
    auto it =
        std::find_if(sets.begin(), sets.end(), [&](const GroupSet& g) { return g.name == set; });
    if (it == sets.end()) {
      sets.emplace_back().name = set;
      it = sets.end() - 1;
    }
    it->sequences.push_back(std::move(s));
  }
  return sets;
}

std::vector<GroupSet> LoadGroupSets(const std::string& root, const io::GroupReadOptions& options) {
  return GroupSetsOf(io::LoadGroupSequences(root, options));
}

std::vector<GroupGrid> DefaultGroupGrids(const std::vector<int>& heading_smoothing_frames) {
  HSM_CHECK(!heading_smoothing_frames.empty(), ConfigError,
            "the heading smoothing grid is empty (give at least 1)");
  constexpr double kPi = std::numbers::pi;
  std::vector<GroupGrid> grids(3);
  grids[0].name = "proximity";
  for (double sd : {0.25, 0.5, 0.75, 1.0, 1.5, 2.0})
    for (double sa : {kPi / 8, kPi / 4, 3 * kPi / 8, kPi / 2, 3 * kPi / 4, kPi})
      for (double thr : {0.01, 0.02, 0.05, 0.1, 0.2, 0.3, 0.5, 0.7}) {
        GroupDetectionOptions o;
        o.method = GroupMethod::kProximity;
        o.heading_smoothing_frames = 1;  // the thesis' baseline sees the headings as they are
        o.proximity.sigma_d_m = sd;
        o.proximity.sigma_a_rad = sa;
        o.proximity_threshold = thr;
        grids[0].candidates.push_back(o);
      }
  grids[1].name = "gcff";
  grids[2].name = "ospace";
  for (double stride : {0.2, 0.3, 0.4, 0.5, 0.6, 0.7})
    for (double mdl : {0.1, 0.2, 0.4, 0.8, 1.6, 3.2})
      for (double vis : {0.0, 0.5}) {
        GroupDetectionOptions o;
        o.method = GroupMethod::kOspace;
        o.stride_m = stride;
        o.mdl_m2 = mdl;
        o.visibility_cost_m2 = vis;
        GroupDetectionOptions gcff = o;
        gcff.crowding_exponent = 0;
        gcff.max_heading_offset_rad = kPi;
        gcff.temporal_bonus_m2 = 0;
        gcff.heading_smoothing_frames = 1;
        grids[1].candidates.push_back(gcff);
        for (double crowding : {0.0, 0.5, 1.0, 1.5, 2.0})
          for (double temporal : {0.0, 0.2, 0.4, 0.8})
            for (int smoothing : heading_smoothing_frames) {
              o.crowding_exponent = crowding;
              o.temporal_bonus_m2 = temporal;
              o.heading_smoothing_frames = smoothing;
              grids[2].candidates.push_back(o);
            }
      }
  return grids;
}

GroupCvResult RunGroupCrossValidation(const std::vector<GroupSet>& sets,
                                      const GroupCvOptions& options) {
  const auto start = std::chrono::steady_clock::now();
  std::set<std::string> recordings;
  for (const auto& s : sets) recordings.insert(s.Recording());
  HSM_CHECK(recordings.size() >= 2, DataError,
            "group cross-validation needs data sets of at least 2 recordings, got ",
            recordings.size());
  std::vector<const io::GroupSequence*> seqs;
  std::vector<int> set_of;  // per sequence
  for (size_t s = 0; s < sets.size(); ++s) {
    long annotated = 0;
    for (const auto& q : sets[s].sequences) {
      seqs.push_back(&q);
      set_of.push_back(static_cast<int>(s));
      annotated += q.AnnotatedFrames();
    }
    HSM_CHECK(annotated > 0, DataError, "group data set '", sets[s].name,
              "' has no annotated frame");
  }
  const std::vector<GroupGrid> grids =
      options.grids.empty() ? DefaultGroupGrids(options.heading_smoothing_frames) : options.grids;
  std::vector<GroupDetectionOptions> grid;
  std::vector<std::pair<int, int>> ranges;  // per grid: [begin, end) in `grid`
  for (const auto& g : grids) {
    HSM_CHECK(!g.candidates.empty(), ConfigError, "group parameter grid '", g.name, "' is empty");
    ranges.emplace_back(static_cast<int>(grid.size()),
                        static_cast<int>(grid.size() + g.candidates.size()));
    grid.insert(grid.end(), g.candidates.begin(), g.candidates.end());
  }
  for (const auto& o : grid) o.Check();

  // Every candidate on every sequence.
  const int nc = static_cast<int>(grid.size());
  std::vector<std::vector<GroupScore>> by_seq(nc, std::vector<GroupScore>(seqs.size()));
  learn::ParallelFor(nc, options.threads, [&](int c) {
    for (size_t q = 0; q < seqs.size(); ++q)
      by_seq[c][q] = EvaluateGroupSequence(*seqs[q], grid[c]);
  });
  std::vector<std::vector<GroupScore>> by_set(nc, std::vector<GroupScore>(sets.size()));
  for (int c = 0; c < nc; ++c)
    for (size_t q = 0; q < seqs.size(); ++q) by_set[c][set_of[q]] += by_seq[c][q];

  // Mean objective over the sets not of `held_out`'s recording (-1: all sets).
  auto objective = [&](int c, int held_out) {
    double sum = 0;
    int n = 0;
    for (size_t s = 0; s < sets.size(); ++s) {
      if (held_out >= 0 && sets[s].Recording() == sets[held_out].Recording()) continue;
      sum += SetObjective(by_set[c][s]);
      ++n;
    }
    return sum / n;
  };
  auto select = [&](int begin, int end, int held_out) {
    int best = begin;
    double best_obj = -1;
    for (int c = begin; c < end; ++c) {
      const double o = objective(c, held_out);
      if (o > best_obj + 1e-12) best = c, best_obj = o;
    }
    return best;
  };

  GroupCvResult r;
  for (const auto& s : sets) r.sets.push_back(s.name);
  r.candidates = nc;
  struct Method {
    std::string name;
    int begin, end;
  };
  std::vector<Method> methods;
  for (size_t g = 0; g < grids.size(); ++g)
    methods.push_back({grids[g].name, ranges[g].first, ranges[g].second});
  methods.push_back({"best", 0, nc});
  for (const auto& m : methods) {
    GroupMethodCv mc;
    mc.method = m.name;
    for (size_t s = 0; s < sets.size(); ++s) {
      const int h = static_cast<int>(s);
      const int c = select(m.begin, m.end, h);
      GroupFold f;
      f.held_out = sets[s].name;
      f.chosen = grid[c];
      f.train_objective = objective(c, h);
      f.held_out_score = by_set[c][s];
      for (size_t q = 0; q < seqs.size(); ++q)
        if (set_of[q] == h) f.sequences.emplace_back(seqs[q]->name, by_seq[c][q]);
      mc.pooled_held_out += f.held_out_score;
      mc.folds.push_back(std::move(f));
    }
    const int c = select(m.begin, m.end, -1);
    mc.final_choice = grid[c];
    mc.final_objective = objective(c, -1);
    for (size_t s = 0; s < sets.size(); ++s)
      mc.final_scores.emplace_back(sets[s].name, by_set[c][s]);
    r.methods.push_back(std::move(mc));
  }
  r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return r;
}

Json GroupCvToJson(const GroupCvResult& r) {
  Json j = JsonHeader("groups-eval", 1);
  j["metric"] =
      "F-formation match |G n H| / max(|G|, |H|) >= T, one-to-one; TP/FP/FN pooled over the "
      "annotated frames; t2_3: T = 2/3, t1: T = 1";
  j["protocol"] =
      "leave-one-set-out; parameters maximise the mean over the other sets of "
      "(F1 at T = 2/3 + F1 at T = 1) / 2";
  j["sets"] = r.sets;
  j["candidates"] = r.candidates;
  Json ms = Json::array();
  for (const auto& m : r.methods) {
    Json jm;
    jm["method"] = m.method;
    Json folds = Json::array();
    for (const auto& f : m.folds) {
      Json jf;
      jf["held_out"] = f.held_out;
      jf["chosen"] = f.chosen.ToJson();
      jf["train_objective"] = f.train_objective;
      jf["held_out_score"] = f.held_out_score.ToJson();
      Json sq = Json::object();
      for (const auto& [name, s] : f.sequences) sq[name] = s.ToJson();
      jf["sequences"] = sq;
      folds.push_back(jf);
    }
    jm["folds"] = folds;
    jm["pooled_held_out"] = m.pooled_held_out.ToJson();
    Json fin;
    fin["chosen"] = m.final_choice.ToJson();
    fin["objective"] = m.final_objective;
    Json fs = Json::object();
    for (const auto& [name, s] : m.final_scores) fs[name] = s.ToJson();
    fin["sets_in_sample"] = fs;
    jm["final"] = fin;
    ms.push_back(jm);
  }
  j["methods"] = ms;
  return j;
}

namespace {

// One draw of the von Mises distribution VM(0, kappa) (Best and Fisher 1979), in (-pi, pi].
double VonMises(double kappa, Rng* rng) {
  const double tau = 1 + std::sqrt(1 + 4 * kappa * kappa);
  const double rho = (tau - std::sqrt(2 * tau)) / (2 * kappa);
  const double r = (1 + rho * rho) / (2 * rho);
  while (true) {
    const double u1 = rng->Uniform01(), u2 = rng->Uniform01(), u3 = rng->Uniform01();
    const double z = std::cos(M_PI * u1);
    const double f = (1 + r * z) / (r + z);
    const double c = kappa * (r - f);
    if (c * (2 - c) - u2 > 0 || std::log(c / u2) + 1 - c >= 0)
      return (u3 > 0.5 ? 1 : -1) * std::acos(std::clamp(f, -1.0, 1.0));
  }
}

}  // namespace

void ResampleSequences(std::vector<GroupSet>* sets, int factor) {
  HSM_CHECK(factor >= 1, UsageError, "the resampling factor must be >= 1, got ", factor);
  if (factor == 1) return;
  for (GroupSet& set : *sets)
    for (io::GroupSequence& seq : set.sequences) {
      std::vector<io::GroupFrame> out;
      out.reserve(seq.frames.size() * factor);
      for (size_t i = 0; i < seq.frames.size(); ++i) {
        io::GroupFrame f = seq.frames[i];
        f.t *= factor;
        out.push_back(std::move(f));
        if (i + 1 == seq.frames.size()) break;
        const io::GroupFrame& a = seq.frames[i];
        const io::GroupFrame& b = seq.frames[i + 1];
        for (int k = 1; k < factor; ++k) {
          const double u = static_cast<double>(k) / factor;
          io::GroupFrame m;
          m.t = a.t * factor + k;
          for (const io::GroupPerson& p : a.people) {
            const auto q = std::find_if(b.people.begin(), b.people.end(),
                                        [&](const io::GroupPerson& x) { return x.id == p.id; });
            if (q == b.people.end()) {
              if (2 * k < factor) m.people.push_back(p);
              continue;
            }
            io::GroupPerson r = p;
            r.x_m = p.x_m + u * (q->x_m - p.x_m);
            r.y_m = p.y_m + u * (q->y_m - p.y_m);
            r.theta_rad = p.theta_rad + u * geometry::WrapToPi(q->theta_rad - p.theta_rad);
            m.people.push_back(r);
          }
          for (const io::GroupPerson& q : b.people) {
            const bool in_a = std::any_of(a.people.begin(), a.people.end(),
                                          [&](const io::GroupPerson& x) { return x.id == q.id; });
            if (!in_a && 2 * k >= factor) m.people.push_back(q);
          }
          out.push_back(std::move(m));
        }
      }
      seq.frames = std::move(out);
    }
}

void PerturbHeadings(std::vector<GroupSet>* sets, double sigma_rad, uint64_t seed) {
  HSM_CHECK(std::isfinite(sigma_rad) && sigma_rad >= 0, UsageError,
            "the heading noise must be >= 0, got ", sigma_rad);
  if (sigma_rad == 0) return;
  const double kappa = 1 / (sigma_rad * sigma_rad);
  Rng rng(seed);
  for (GroupSet& set : *sets)
    for (io::GroupSequence& seq : set.sequences)
      for (io::GroupFrame& f : seq.frames)
        for (io::GroupPerson& p : f.people) p.theta_rad += VonMises(kappa, &rng);
}

std::string GroupCvMarkdown(const GroupCvResult& r) {
  std::string md = "# Conversational-group detection: leave-one-set-out\n\n";
  md +=
      "Parameters chosen on the other sets (mean of (F1@2/3 + F1@1) / 2 over sets), scored on "
      "the held-out set; TP/FP/FN pooled over its annotated frames.\n\n";
  std::vector<std::vector<std::string>> rows;
  auto cells = [](const GroupScore& s) {
    return std::vector<std::string>{Fixed(s.loose.Precision(), 3), Fixed(s.loose.Recall(), 3),
                                    Fixed(s.loose.F1(), 3),        Fixed(s.strict.Precision(), 3),
                                    Fixed(s.strict.Recall(), 3),   Fixed(s.strict.F1(), 3)};
  };
  for (const auto& m : r.methods) {
    for (const auto& f : m.folds) {
      std::vector<std::string> row = {m.method, f.held_out};
      const auto c = cells(f.held_out_score);
      row.insert(row.end(), c.begin(), c.end());
      row.push_back(f.chosen.Describe());
      rows.push_back(row);
    }
    std::vector<std::string> row = {m.method, "all (pooled)"};
    const auto c = cells(m.pooled_held_out);
    row.insert(row.end(), c.begin(), c.end());
    row.push_back("");
    rows.push_back(row);
  }
  md += MarkdownTable({"method", "held-out set", "P@2/3", "R@2/3", "F1@2/3", "P@1", "R@1", "F1@1",
                       "chosen on the other sets"},
                      rows);
  md += "\n## Final parameters (chosen on all sets)\n\n";
  rows.clear();
  for (const auto& m : r.methods) {
    for (const auto& [name, s] : m.final_scores) {
      std::vector<std::string> row = {m.method, name};
      const auto c = cells(s);
      row.insert(row.end(), c.begin(), c.end());
      rows.push_back(row);
    }
    md += "- " + m.method + ": " + m.final_choice.Describe() + " (objective " +
          Fixed(m.final_objective, 3) + ")\n";
  }
  md += "\nIn-sample scores of the final parameters:\n\n";
  md += MarkdownTable({"method", "set", "P@2/3", "R@2/3", "F1@2/3", "P@1", "R@1", "F1@1"}, rows);
  return md;
}

}  // namespace hsm::eval
