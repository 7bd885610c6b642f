#include "hsm/planning/planner.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <set>
#include <unordered_map>

#include "hsm/core/error.h"

// Branch and bound (PlanBranchAndBound), why it is exact:
//  * Bound. From a node at time t with r moves left, every continuation is at most r moves, each
//    a distinct not-yet-done candidate or a wait (term 0). Candidate c cannot finish before
//    t + min_ms(c) (its serve actions, plus the preparation and the source->target leg when the
//    robot cannot be carrying its item), and its term presence * EU is sample-and-hold on the
//    forecast steps, so its term in any continuation is <= max(0, max over steps j >=
//    index(t + min_ms(c)) of term_c[j]) =: ub_c(t). A continuation's value is then <= the sum of
//    the r largest ub_c(t) (waits and shorter sequences contribute 0 <= ub). The constraint on
//    consecutive tasks and travel between tasks are relaxed away, which only loosens the bound.
//    A child is pruned when score + bound < best - margin, where margin (1e-9 of the largest
//    possible |score|) exceeds any floating-point rounding of the sums, so no sequence that could
//    tie or beat the incumbent is ever pruned and the tie rule sees the same sequences as DFS.
//  * Transposition table, keyed on the complete search state: (time in integer ms, node, done
//    set, carried items, last target and streak, depth). Two prefixes reaching the same key have
//    exactly the same set of continuations with exactly the same terms (terms depend only on
//    the state and the move), and a sequence's score is prefix + terms added left to right. IEEE
//    addition is monotone, so a prefix with a lower score can never beat the stored one with any
//    continuation; it can only tie after rounding, which is excluded when the stored score is
//    higher by more than the margin, or resolved by the tie rule when the stored prefix is also
//    lexicographically smaller (same length, so the full sequences compare like the prefixes).
//    The stored prefix's subtree has been searched completely by then (a node at depth d is never
//    an ancestor of another at depth d), up to subtrees pruned against an incumbent that only
//    grew. We do NOT merge states that differ only in time: the forecast makes the score-to-go
//    non-monotone in the start time (waiting can pay), so "earlier is better" is not provable.
//  * Move ordering: children by decreasing term (then candidate index), so a good incumbent is
//    found at once; ordering changes only which nodes are pruned, never the optimum.

namespace hsm::planning {
namespace {

constexpr int kMaxCandidates = 63;
constexpr int kMaxHorizon = 32;
constexpr int kMaxItems = 16;
constexpr int kMaxItemCount = 15;

int64_t Ms(double s) { return std::llround(s * 1000.0); }

// The delay discount of forecast step j: (1 - discount_per_hour)^(j step_s / 3600).
double Discount(const PlannerOptions& o, double step_s, int j) {
  return o.discount_per_hour == 0 ? 1.0 : std::pow(1.0 - o.discount_per_hour, j * step_s / 3600.0);
}

struct CompiledCandidate {
  int target = -1;
  int source = -1;  // node of the item's source; -1: none
  int item = -1;    // item id; -1: the task carries nothing
  int64_t prepare_ms = 0, serve_ms = 0;
  int64_t min_ms = 0;          // lower bound of its duration from any reachable state
  int64_t max_ms = 0;          // upper bound of its duration from any state
  bool eligible = true;        // false: filtered out (requested_only) or never feasible
  std::vector<double> term;    // presence * EU per forecast step
  std::vector<double> suffix;  // suffix maxima of max(0, term)
};

struct State {
  int64_t t = 0;  // ms since now
  uint64_t done = 0;
  uint64_t carried = 0;  // 4 bits of count per item id
  int loc = 0;
  int last = -1;
  int streak = 0;
  bool operator==(const State& o) const = default;
};

int ItemCount(uint64_t carried, int item) { return static_cast<int>((carried >> (4 * item)) & 15); }

// The problem with names resolved, times in ms and the per-step terms precomputed.
class Compiled {
 public:
  Compiled(const PlanningProblem& p, const BehaviourTable& table, const PlannerOptions& o)
      : n_(static_cast<int>(p.nodes.size())),
        c_(static_cast<int>(p.candidates.size())),
        step_ms_(Ms(p.step_s)),
        wait_ms_(Ms(o.wait_s > 0 ? o.wait_s : p.step_s)),
        allow_wait_(o.allow_wait),
        max_consecutive_(o.max_consecutive_per_person) {
    p.Check(table);
    o.Check();
    if (allow_wait_) max_move_ms_ = wait_ms_;
    travel_.resize(static_cast<size_t>(n_) * n_);
    for (int a = 0; a < n_; ++a)
      for (int b = 0; b < n_; ++b) travel_[a * n_ + b] = Ms(p.travel_s[a][b]);
    // Item ids: every token a candidate hands over.
    std::map<std::string, int> items;
    auto token_of = [&](const Candidate& cand) {
      const TaskSpec& task = table.Task(cand.task);
      return task.item.empty() ? std::string() : (cand.item.empty() ? task.item : cand.item);
    };
    for (const Candidate& cand : p.candidates) {
      const std::string tok = token_of(cand);
      if (!tok.empty() && !items.count(tok)) {
        const int id = static_cast<int>(items.size());
        items[tok] = id;
      }
    }
    HSM_CHECK(static_cast<int>(items.size()) <= kMaxItems, DataError,
              "planning problem: ", items.size(), " distinct carried-item tokens, at most ",
              kMaxItems);
    std::vector<int> counts(items.size(), 0);
    for (const std::string& tok : p.carried)
      if (auto it = items.find(tok); it != items.end()) ++counts[it->second];
    for (size_t i = 0; i < counts.size(); ++i) {
      HSM_CHECK(counts[i] <= kMaxItemCount, DataError, "planning problem: the robot carries more ",
                "than ", kMaxItemCount, " of one item");
      initial_.carried |= static_cast<uint64_t>(counts[i]) << (4 * i);
    }
    initial_.loc = p.robot_node;
    if (max_consecutive_ > 0) {
      initial_.last = p.last_target;
      initial_.streak = p.last_target >= 0 ? p.streak : 0;
    }
    for (const Candidate& cand : p.candidates) {
      const TaskSpec& task = table.Task(cand.task);
      CompiledCandidate cc;
      cc.target = cand.target;
      const std::string tok = token_of(cand);
      cc.item = tok.empty() ? -1 : items.at(tok);
      if (task.source == "pickup")
        cc.source = cand.pickup;
      else if (!task.source.empty())
        cc.source = p.Node(task.source);
      for (const auto& a : task.prepare) cc.prepare_ms += Ms(a.duration_s);
      for (const auto& a : task.serve) cc.serve_ms += Ms(a.duration_s);
      const bool may_carry = cc.item >= 0 && ItemCount(initial_.carried, cc.item) > 0;
      cc.eligible =
          (!o.requested_only || cand.requested) && (cc.item < 0 || may_carry || cc.source >= 0);
      cc.min_ms = cc.serve_ms;
      if (cc.item >= 0 && !may_carry && cc.source >= 0)
        cc.min_ms += cc.prepare_ms + Travel(cc.source, cc.target);
      for (int a = 0; a < n_; ++a) {
        int64_t d = Travel(a, cc.target);
        if (cc.item >= 0 && cc.source >= 0)
          d = std::max(d, Travel(a, cc.source) + cc.prepare_ms + Travel(cc.source, cc.target));
        cc.max_ms = std::max(cc.max_ms, d + cc.serve_ms);
      }
      if (cc.eligible) max_move_ms_ = std::max(max_move_ms_, cc.max_ms);
      const Forecast& f = p.forecasts[cand.target];
      const int steps = static_cast<int>(f.contexts.size());
      cc.term.resize(steps);
      cc.suffix.resize(steps);
      std::vector<double> u(table.labels.size());  // U(T, e), looked up once per candidate
      for (int e = 0; e < table.labels.size(); ++e) u[e] = table.Utility(task, e, cand.priority);
      for (int j = 0; j < steps; ++j) {
        const double discount = Discount(o, p.step_s, j);
        double eu = cand.requested ? o.request_bonus : 0.0;
        for (int e = 0; e < table.labels.size(); ++e) eu += f.contexts[j][e] * u[e];
        const double presence = f.presence.empty() ? 1.0 : f.presence[j];
        cc.term[j] = discount * presence * eu;
        max_abs_term_ = std::max(max_abs_term_, std::abs(cc.term[j]));
      }
      double m = 0;
      for (int j = steps - 1; j >= 0; --j) cc.suffix[j] = m = std::max(m, cc.term[j]);
      cand_.push_back(std::move(cc));
    }
  }

  int candidates() const { return c_; }
  int moves() const { return c_ + 1; }  // the last is wait
  int wait_move() const { return c_; }
  const State& initial() const { return initial_; }
  const CompiledCandidate& cand(int i) const { return cand_[i]; }
  double max_abs_term() const { return max_abs_term_; }
  int64_t Travel(int a, int b) const { return travel_[static_cast<size_t>(a) * n_ + b]; }
  int eligible_moves() const {
    int k = allow_wait_ ? 1 : 0;
    for (const auto& c : cand_) k += c.eligible;
    return k;
  }

  int Index(const CompiledCandidate& c, int64_t t) const {
    const int64_t i = (t + step_ms_ / 2) / step_ms_;
    return static_cast<int>(std::min<int64_t>(i, static_cast<int64_t>(c.term.size()) - 1));
  }

  // The state after move m from s and the move's term; false when m is not allowed.
  bool Apply(const State& s, int m, State* out, double* term, bool* used_carried = nullptr) const {
    if (m == c_) {
      if (!allow_wait_) return false;
      *out = s;
      out->t += wait_ms_;
      *term = 0.0;
      return true;
    }
    const CompiledCandidate& c = cand_[m];
    if (!c.eligible || (s.done >> m) & 1) return false;
    if (max_consecutive_ > 0 && c.target == s.last && s.streak >= max_consecutive_) return false;
    *out = s;
    int64_t d;
    bool carried = false;
    if (c.item >= 0 && ItemCount(s.carried, c.item) > 0) {
      d = Travel(s.loc, c.target) + c.serve_ms;
      out->carried -= uint64_t{1} << (4 * c.item);
      carried = true;
    } else if (c.source >= 0) {
      d = Travel(s.loc, c.source) + c.prepare_ms + Travel(c.source, c.target) + c.serve_ms;
    } else if (c.item >= 0) {
      return false;  // nothing to hand over and nowhere to get it
    } else {
      d = Travel(s.loc, c.target) + c.serve_ms;
    }
    if (used_carried) *used_carried = carried;
    out->t = s.t + d;
    out->loc = c.target;
    out->done |= uint64_t{1} << m;
    if (max_consecutive_ > 0) {
      out->streak = c.target == s.last ? s.streak + 1 : 1;
      out->last = c.target;
    }
    *term = c.term[Index(c, out->t)];
    return true;
  }

  // Upper bound on the value of any continuation of at most r moves from s (see the top).
  double Bound(const State& s, int r) const {
    if (r <= 0) return 0.0;
    double top[kMaxHorizon + 1];
    int k = 0;
    for (int i = 0; i < c_; ++i) {
      const CompiledCandidate& c = cand_[i];
      if (!c.eligible || (s.done >> i) & 1) continue;
      // The k-th move of the continuation (k <= r) ends by s.t + (k - 1) max_move + max_ms(c).
      const int lo = Index(c, s.t + c.min_ms);
      const int hi = Index(c, s.t + (r - 1) * max_move_ms_ + c.max_ms);
      double v = c.suffix[lo];
      if (hi + 1 < static_cast<int>(c.term.size())) {
        v = 0;
        for (int j = lo; j <= hi; ++j) v = std::max(v, c.term[j]);
      }
      if (v <= 0) continue;
      // Insert into the descending top-r list.
      int pos;
      if (k < r) {
        pos = k++;
      } else {
        if (v <= top[r - 1]) continue;
        pos = r - 1;
      }
      while (pos > 0 && top[pos - 1] < v) {
        top[pos] = top[pos - 1];
        --pos;
      }
      top[pos] = v;
    }
    double sum = 0;
    for (int i = 0; i < k; ++i) sum += top[i];
    return sum;
  }

 private:
  int n_, c_;
  int64_t step_ms_, wait_ms_;
  bool allow_wait_;
  int max_consecutive_;
  std::vector<int64_t> travel_;
  std::vector<CompiledCandidate> cand_;
  State initial_;
  double max_abs_term_ = 0;
  int64_t max_move_ms_ = 0;  // longest duration of any move (wait included)
};

struct KeyHash {
  size_t operator()(const std::pair<State, int>& k) const {
    auto mix = [](uint64_t h, uint64_t v) {
      h ^= v + 0x9e3779b97f4a7c15ULL + (h << 6) + (h >> 2);
      return h;
    };
    uint64_t h = static_cast<uint64_t>(k.first.t);
    h = mix(h, k.first.done);
    h = mix(h, k.first.carried);
    h = mix(h, static_cast<uint64_t>(k.first.loc) << 32 | static_cast<uint32_t>(k.first.last));
    h = mix(h, static_cast<uint64_t>(k.first.streak) << 32 | static_cast<uint32_t>(k.second));
    return static_cast<size_t>(h * 0xbf58476d1ce4e5b9ULL >> 7);
  }
};

class Search {
 public:
  Search(const Compiled& c, int horizon, const PlannerOptions& o)
      : c_(c),
        horizon_(horizon),
        node_limit_(o.node_limit),
        use_memo_(o.use_memo),
        memo_max_(o.memo_max_entries),
        margin_(1e-9 * (1.0 + horizon * c.max_abs_term())),
        children_(horizon) {}

  void RunDfs() { Dfs(0, c_.initial(), 0.0); }
  void RunBnb() { Bnb(0, c_.initial(), 0.0); }

  std::vector<int> best_seq;
  double best = 0.0;
  int64_t expansions = 0;
  bool aborted = false;

 private:
  struct Child {
    int move;
    double term;
    State state;
  };

  void Consider(double score) {
    if (score > best || (score == best && seq_ < best_seq)) {
      best = score;
      best_seq = seq_;
    }
  }

  void Dfs(int depth, const State& s, double score) {
    Consider(score);
    if (depth == horizon_) return;
    State child;
    double term;
    for (int m = 0; m < c_.moves(); ++m) {
      if (!c_.Apply(s, m, &child, &term)) continue;
      ++expansions;
      seq_.push_back(m);
      Dfs(depth + 1, child, score + term);
      seq_.pop_back();
    }
  }

  void Bnb(int depth, const State& s, double score) {
    Consider(score);
    if (depth == horizon_ || aborted) return;
    std::vector<Child>& kids = children_[depth];
    kids.clear();
    State child;
    double term;
    for (int m = 0; m < c_.moves(); ++m) {
      if (!c_.Apply(s, m, &child, &term)) continue;
      if (++expansions > node_limit_) {
        aborted = true;
        return;
      }
      kids.push_back({m, term, child});
    }
    std::sort(kids.begin(), kids.end(), [](const Child& a, const Child& b) {
      return a.term != b.term ? a.term > b.term : a.move < b.move;
    });
    const int remaining = horizon_ - depth - 1;
    for (size_t i = 0; i < kids.size() && !aborted; ++i) {
      // Copy: deeper levels use other buffers, but keep the loop independent of them anyway.
      const Child k = kids[i];
      const double s2 = score + k.term;
      if (s2 + c_.Bound(k.state, remaining) < best - margin_) continue;
      seq_.push_back(k.move);
      if (use_memo_ && remaining > 0 && Dominated(k.state, depth + 1, s2)) {
        seq_.pop_back();
        continue;
      }
      Bnb(depth + 1, k.state, s2);
      seq_.pop_back();
    }
  }

  // True when a stored prefix to the same state dominates seq_ (score s); stores seq_ otherwise.
  bool Dominated(const State& st, int depth, double s) {
    auto key = std::make_pair(st, depth);
    auto it = memo_.find(key);
    if (it != memo_.end()) {
      Entry& e = it->second;
      if (e.score - s > margin_ || (e.score >= s && e.prefix < seq_)) return true;
      if (s > e.score || (s == e.score && seq_ < e.prefix)) {
        e.score = s;
        e.prefix = seq_;
      }
      return false;
    }
    if (memo_.size() < memo_max_) memo_.emplace(key, Entry{s, seq_});
    return false;
  }

  struct Entry {
    double score;
    std::vector<int> prefix;
  };

  const Compiled& c_;
  int horizon_;
  int64_t node_limit_;
  bool use_memo_;
  size_t memo_max_;
  double margin_;
  std::vector<int> seq_;
  std::vector<std::vector<Child>> children_;
  std::unordered_map<std::pair<State, int>, Entry, KeyHash> memo_;
};

void CheckHorizon(int horizon) {
  HSM_CHECK(horizon >= 1 && horizon <= kMaxHorizon, ConfigError, "planning horizon N_p = ", horizon,
            " must be in [1, ", kMaxHorizon, "] tasks");
}

Plan BuildPlan(const PlanningProblem& p, const BehaviourTable& table, const PlannerOptions& o,
               const Compiled& c, const Search& s, const std::string& method, int horizon) {
  Plan plan;
  plan.method = method;
  plan.horizon = horizon;
  plan.sequence = s.best_seq;
  plan.score = s.best;
  plan.expansions = s.expansions;
  plan.optimal = !s.aborted;
  State st = c.initial();
  std::vector<std::string> carried = p.carried;
  bool first = true;
  for (int m : s.best_seq) {
    State next;
    double term;
    bool used = false;
    const bool ok = c.Apply(st, m, &next, &term, &used);
    HSM_CHECK(ok, DataError, "planner: internal error replaying the plan");
    PlanStep step;
    step.start_s = p.now_s + st.t / 1000.0;
    step.finish_s = p.now_s + next.t / 1000.0;
    if (m != c.wait_move()) {
      const Candidate& cand = p.candidates[m];
      const TaskSpec& task = table.Task(cand.task);
      step.candidate = m;
      const int j = c.Index(c.cand(m), next.t);
      const Forecast& f = p.forecasts[cand.target];
      const Distribution& pe = f.contexts[j];
      step.success_probability = f.presence.empty() ? 1.0 : f.presence[j];
      step.expected_utility = cand.requested ? o.request_bonus : 0.0;
      step.interrupt_probability = 0;
      int lowest = 3;
      for (int e = 0; e < table.labels.size(); ++e) {
        step.expected_utility += pe[e] * table.Utility(task, e, cand.priority);
        if (table.MayInterrupt(e, cand.priority)) step.interrupt_probability += pe[e];
        if (pe[e] >= o.volume_threshold)
          lowest = std::min(lowest, static_cast<int>(table.contexts[e].volume));
      }
      step.score_term = term;
      step.discount = Discount(o, p.step_s, j);
      step.volume = lowest < 3 ? static_cast<Volume>(lowest) : table.contexts[Argmax(pe)].volume;
      step.may_interrupt = step.interrupt_probability >= o.interrupt_threshold;
      if (first) {
        first = false;
        plan.first_task_primitives = ExpandTask(p, table, cand, st.loc, carried);
        plan.volume = step.volume;
        plan.may_interrupt = step.may_interrupt;
      }
      if (used) {
        const std::string tok = cand.item.empty() ? task.item : cand.item;
        carried.erase(std::find(carried.begin(), carried.end(), tok));
      }
    } else {
      step.interrupt_probability = 0;
      step.may_interrupt = false;
    }
    plan.steps.push_back(step);
    st = next;
  }
  return plan;
}

}  // namespace

int PlanningProblem::Node(const std::string& name) const {
  for (size_t i = 0; i < nodes.size(); ++i)
    if (nodes[i] == name) return static_cast<int>(i);
  throw DataError("planning problem: no node named '" + name + "'");
}

void PlanningProblem::Check(const BehaviourTable& table) const {
  const int n = static_cast<int>(nodes.size());
  HSM_CHECK(n >= 1, DataError, "planning problem: no nodes");
  std::set<std::string> names(nodes.begin(), nodes.end());
  HSM_CHECK(static_cast<int>(names.size()) == n, DataError, "planning problem: node names repeat");
  HSM_CHECK(std::isfinite(now_s), DataError, "planning problem: now_s is not finite");
  HSM_CHECK(std::isfinite(step_s) && step_s >= 1e-3, DataError,
            "planning problem: step_s must be >= 0.001 s, got ", step_s);
  HSM_CHECK(static_cast<int>(travel_s.size()) == n, DataError, "planning problem: travel_s has ",
            travel_s.size(), " rows for ", n, " nodes");
  for (int a = 0; a < n; ++a) {
    HSM_CHECK(static_cast<int>(travel_s[a].size()) == n, DataError, "planning problem: travel_s[",
              a, "] has ", travel_s[a].size(), " entries for ", n, " nodes");
    for (int b = 0; b < n; ++b)
      HSM_CHECK(
          std::isfinite(travel_s[a][b]) && travel_s[a][b] >= 0 && (a != b || travel_s[a][b] == 0),
          DataError, "planning problem: travel_s[", a, "][", b, "] = ", travel_s[a][b],
          " (need finite, >= 0, 0 on the diagonal)");
  }
  HSM_CHECK(robot_node >= 0 && robot_node < n, DataError, "planning problem: robot_node ",
            robot_node, " out of range");
  HSM_CHECK(last_target >= -1 && last_target < n && streak >= 0, DataError,
            "planning problem: bad last_target / streak");
  HSM_CHECK(static_cast<int>(forecasts.size()) == n, DataError,
            "planning problem: ", forecasts.size(), " forecasts for ", n, " nodes");
  for (int i = 0; i < n; ++i) {
    const Forecast& f = forecasts[i];
    const std::string w = "planning problem: forecasts[" + nodes[i] + "]";
    HSM_CHECK(f.presence.empty() || f.presence.size() == f.contexts.size(), DataError, w,
              ": presence has ", f.presence.size(), " steps, contexts ", f.contexts.size());
    for (size_t j = 0; j < f.contexts.size(); ++j) {
      HSM_CHECK(static_cast<int>(f.contexts[j].size()) == table.labels.size(), DataError, w,
                ".contexts[", j, "] has ", f.contexts[j].size(), " values for ",
                table.labels.size(), " labels");
      CheckDistribution(f.contexts[j], 1e-6, w + ".contexts[" + std::to_string(j) + "]: ");
    }
    for (double v : f.presence)
      HSM_CHECK(v >= 0 && v <= 1, DataError, w, ": presence ", v, " not in [0, 1]");
  }
  HSM_CHECK(static_cast<int>(candidates.size()) <= kMaxCandidates, DataError,
            "planning problem: ", candidates.size(), " candidates, at most ", kMaxCandidates);
  for (size_t k = 0; k < candidates.size(); ++k) {
    const Candidate& c = candidates[k];
    const std::string w =
        "planning problem: candidates[" + std::to_string(k) + "] (" + c.task + ")";
    const TaskSpec& task = table.Task(c.task);
    HSM_CHECK(c.target >= 0 && c.target < n, DataError, w, ": target ", c.target, " out of range");
    HSM_CHECK(!forecasts[c.target].contexts.empty(), DataError, w, ": target ", nodes[c.target],
              " has no context forecast");
    if (task.source == "pickup")
      HSM_CHECK(c.pickup >= 0 && c.pickup < n, DataError, w, ": needs a pickup node, got ",
                c.pickup);
    else if (!task.source.empty())
      HSM_CHECK(names.count(task.source), DataError, w, ": needs node '", task.source,
                "', not among the problem's nodes");
  }
}

void PlannerOptions::Check() const {
  HSM_CHECK(std::isfinite(wait_s) && wait_s >= 0, ConfigError,
            "planner.wait_s must be >= 0 s, got ", wait_s);
  HSM_CHECK(max_consecutive_per_person >= 0, ConfigError,
            "planner.max_consecutive_per_person must be >= 0, got ", max_consecutive_per_person);
  HSM_CHECK(std::isfinite(discount_per_hour) && discount_per_hour >= 0 && discount_per_hour < 1,
            ConfigError, "planner.discount_per_hour must be in [0, 1), got ", discount_per_hour);
  HSM_CHECK(std::isfinite(request_bonus) && request_bonus >= 0, ConfigError,
            "planner.request_bonus must be >= 0, got ", request_bonus);
  HSM_CHECK(volume_threshold > 0 && volume_threshold <= 1, ConfigError,
            "planner.volume_threshold must be in (0, 1], got ", volume_threshold);
  HSM_CHECK(interrupt_threshold > 0 && interrupt_threshold <= 1, ConfigError,
            "planner.interrupt_threshold must be in (0, 1], got ", interrupt_threshold);
  HSM_CHECK(dfs_max_sequences >= 1, ConfigError, "planner.dfs_max_sequences must be >= 1, got ",
            dfs_max_sequences);
  HSM_CHECK(node_limit >= 1, ConfigError, "planner.node_limit must be >= 1, got ", node_limit);
}

PlannerOptions ReadPlannerOptions(const Config& c) {
  PlannerOptions o;
  c.Get("allow_wait", &o.allow_wait);
  c.Get("wait_s", &o.wait_s);
  c.Get("max_consecutive_per_person", &o.max_consecutive_per_person);
  c.Get("requested_only", &o.requested_only);
  c.Get("request_bonus", &o.request_bonus);
  c.Get("discount_per_hour", &o.discount_per_hour);
  c.Get("volume_threshold", &o.volume_threshold);
  c.Get("interrupt_threshold", &o.interrupt_threshold);
  c.Get("dfs_max_sequences", &o.dfs_max_sequences);
  c.Get("node_limit", &o.node_limit);
  c.Get("use_memo", &o.use_memo);
  c.Get("memo_max_entries", &o.memo_max_entries);
  o.Check();
  return o;
}

std::vector<MotionPrimitive> ExpandTask(const PlanningProblem& problem, const BehaviourTable& table,
                                        const Candidate& goal, int robot_node,
                                        const std::vector<std::string>& carried) {
  const TaskSpec& task = table.Task(goal.task);
  const int n = static_cast<int>(problem.nodes.size());
  HSM_CHECK(robot_node >= 0 && robot_node < n && goal.target >= 0 && goal.target < n, DataError,
            "ExpandTask(", goal.task, "): node out of range");
  std::vector<MotionPrimitive> mps;
  int at = robot_node;
  auto go = [&](int to) {
    if (to != at) mps.push_back({"go_to", to, problem.travel_s[at][to]});
    at = to;
  };
  const std::string tok = task.item.empty() ? "" : (goal.item.empty() ? task.item : goal.item);
  const bool has = !tok.empty() && std::find(carried.begin(), carried.end(), tok) != carried.end();
  if (!tok.empty() && !has) {
    HSM_CHECK(!task.source.empty(), DataError, "ExpandTask(", goal.task,
              "): the robot does not carry '", tok, "' and the task has no source");
    const int source = task.source == "pickup" ? goal.pickup : problem.Node(task.source);
    HSM_CHECK(source >= 0 && source < n, DataError, "ExpandTask(", goal.task,
              "): needs a pickup node");
    go(source);
    for (const auto& a : task.prepare) mps.push_back({a.action, at, a.duration_s});
  }
  go(goal.target);
  for (const auto& a : task.serve) mps.push_back({a.action, at, a.duration_s});
  return mps;
}

Plan PlanDepthLimitedDfs(const PlanningProblem& problem, const BehaviourTable& table,
                         const PlannerOptions& options, int horizon) {
  CheckHorizon(horizon);
  const Compiled c(problem, table, options);
  const double m = c.eligible_moves();
  const double sequences = std::pow(m, horizon);
  HSM_CHECK(sequences <= options.dfs_max_sequences, ConfigError, "depth-limited DFS over ",
            c.eligible_moves(), " moves at horizon ", horizon, " would examine up to ", sequences,
            " sequences, more than planner.dfs_max_sequences = ", options.dfs_max_sequences,
            "; lower the horizon or use branch and bound");
  Search s(c, horizon, options);
  s.RunDfs();
  return BuildPlan(problem, table, options, c, s, "dfs", horizon);
}

Plan PlanBranchAndBound(const PlanningProblem& problem, const BehaviourTable& table,
                        const PlannerOptions& options, int horizon) {
  CheckHorizon(horizon);
  const Compiled c(problem, table, options);
  Search s(c, horizon, options);
  s.RunBnb();
  return BuildPlan(problem, table, options, c, s, "branch_and_bound", horizon);
}

Json PlanToJson(const Plan& plan, const PlanningProblem& problem) {
  Json j = JsonHeader("plan", 1);
  j["method"] = plan.method;
  j["horizon"] = plan.horizon;
  j["now_s"] = problem.now_s;
  j["robot_node"] = problem.nodes.at(problem.robot_node);
  j["score"] = plan.score;
  j["optimal"] = plan.optimal;
  j["expansions"] = plan.expansions;
  j["volume"] = VolumeName(plan.volume);
  j["may_interrupt"] = plan.may_interrupt;
  Json steps = Json::array();
  for (const PlanStep& s : plan.steps) {
    Json js;
    if (s.candidate < 0) {
      js["task"] = "wait";
    } else {
      const Candidate& c = problem.candidates.at(s.candidate);
      js["task"] = c.task;
      js["candidate"] = s.candidate;
      if (!c.id.empty()) js["id"] = c.id;
      js["target"] = problem.nodes.at(c.target);
      if (c.pickup >= 0) js["pickup"] = problem.nodes.at(c.pickup);
      js["priority"] = PriorityName(c.priority);
      js["requested"] = c.requested;
      js["volume"] = VolumeName(s.volume);
      js["interrupt_probability"] = s.interrupt_probability;
      js["may_interrupt"] = s.may_interrupt;
    }
    js["start_s"] = s.start_s;
    js["finish_s"] = s.finish_s;
    js["expected_utility"] = s.expected_utility;
    js["success_probability"] = s.success_probability;
    js["score_term"] = s.score_term;
    js["discount"] = s.discount;
    steps.push_back(js);
  }
  j["steps"] = steps;
  Json mps = Json::array();
  for (const MotionPrimitive& m : plan.first_task_primitives)
    mps.push_back(
        {{"action", m.action}, {"node", problem.nodes.at(m.node)}, {"duration_s", m.duration_s}});
  j["first_task_motion_primitives"] = mps;
  return j;
}

}  // namespace hsm::planning
