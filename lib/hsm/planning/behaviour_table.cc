#include "hsm/planning/behaviour_table.h"

#include <cmath>

#include "hsm/core/error.h"

namespace hsm::planning {

const char* VolumeName(Volume v) {
  switch (v) {
    case Volume::kLow:
      return "low";
    case Volume::kMedium:
      return "medium";
    case Volume::kHigh:
      return "high";
  }
  return "?";
}

const char* PriorityName(Priority p) {
  switch (p) {
    case Priority::kNormal:
      return "normal";
    case Priority::kImportant:
      return "important";
    case Priority::kEmergent:
      return "emergent";
  }
  return "?";
}

Volume ParseVolume(const std::string& s, const std::string& where) {
  for (Volume v : {Volume::kLow, Volume::kMedium, Volume::kHigh})
    if (s == VolumeName(v)) return v;
  throw ConfigError(where + "volume must be low, medium or high, got '" + s + "'");
}

Priority ParsePriority(const std::string& s, const std::string& where) {
  for (Priority p : {Priority::kNormal, Priority::kImportant, Priority::kEmergent})
    if (s == PriorityName(p)) return p;
  throw ConfigError(where + "priority must be normal, important or emergent, got '" + s + "'");
}

double TaskSpec::PrepareSeconds() const {
  double s = 0;
  for (const auto& a : prepare) s += a.duration_s;
  return s;
}

double TaskSpec::ServeSeconds() const {
  double s = 0;
  for (const auto& a : serve) s += a.duration_s;
  return s;
}

BehaviourTable BehaviourTable::Thesis() {
  BehaviourTable t;
  using V = Volume;
  using P = Priority;
  // Table 3-2, in the order of LabelSet::OfficeContexts().
  t.contexts = {{V::kLow, P::kImportant}, {V::kLow, P::kImportant}, {V::kMedium, P::kNormal},
                {V::kLow, P::kEmergent},  {V::kHigh, P::kNormal},   {V::kMedium, P::kNormal}};
  auto act = [](const std::string& target_action, double s) {
    return TaskSpec{{}, 0, "", "", {}, {{target_action, s}}};
  };
  TaskSpec coffee;
  coffee.utility = {{"concentrating", 8}, {"tired", 8}};
  coffee.item = "coffee";
  coffee.source = "kitchen";
  coffee.prepare = {{"fetch_cup", 10}, {"fill_coffee", 20}};
  coffee.serve = {{"hand_over", 10}};
  t.tasks["serve_coffee"] = coffee;
  TaskSpec snacks;
  snacks.utility = {{"social", 8}};
  snacks.item = "snack";
  snacks.source = "kitchen";
  snacks.prepare = {{"fetch_snack", 10}};
  snacks.serve = {{"hand_over", 10}};
  t.tasks["serve_snacks"] = snacks;
  t.tasks["book_massage"] = act("book_massage", 30);
  t.tasks["book_massage"].utility = {{"tired", 7}};
  t.tasks["play_music"] = act("play_music", 10);
  t.tasks["play_music"].utility = {{"tired", 6}, {"relaxed", 8}};
  t.tasks["turn_off_lights"] = act("turn_off_lights", 5);
  t.tasks["turn_off_lights"].utility = {{"napping", 8}};
  t.tasks["report_news"] = act("report_news", 60);
  t.tasks["report_news"].utility = {{"social", 7}};
  t.tasks["shake_hands"] = act("shake_hands", 10);
  t.tasks["shake_hands"].utility = {{"social", 6}};
  t.tasks["greeting"] = act("greeting", 5);
  t.tasks["greeting"].utility = {{"neutral", 3}};
  TaskSpec document;
  document.message_utility = 6;
  document.item = "document";
  document.source = "pickup";
  document.prepare = {{"pick_up", 10}};
  document.serve = {{"hand_over", 10}};
  t.tasks["deliver_document"] = document;
  TaskSpec message = act("speak_message", 15);
  message.message_utility = 6;
  t.tasks["deliver_message"] = message;
  return t;
}

const TaskSpec& BehaviourTable::Task(const std::string& name) const {
  auto it = tasks.find(name);
  if (it == tasks.end()) {
    std::string all;
    for (const auto& [n, _] : tasks) all += (all.empty() ? "" : ", ") + n;
    throw DataError("unknown task '" + name + "' (tasks: " + all + ")");
  }
  return it->second;
}

double BehaviourTable::Utility(const TaskSpec& task, int e, Priority priority) const {
  const ContextBehaviour& c = contexts.at(e);
  if (task.is_message()) return c.Allows(priority) ? task.message_utility : disturbance_penalty;
  auto it = task.utility.find(labels.name(e));
  const double u = it == task.utility.end() ? 0.0 : it->second;
  if (u == 0 && !c.Allows(Priority::kNormal)) return disturbance_penalty;
  return u;
}

double BehaviourTable::Utility(const std::string& task, int e, Priority priority) const {
  return Utility(Task(task), e, priority);
}

void BehaviourTable::Check() const {
  HSM_CHECK(static_cast<int>(contexts.size()) == labels.size(), ConfigError,
            "behaviours: ", contexts.size(), " context rows for ", labels.size(), " labels");
  HSM_CHECK(std::isfinite(disturbance_penalty) && disturbance_penalty <= 0, ConfigError,
            "behaviours.disturbance_penalty must be <= 0, got ", disturbance_penalty);
  HSM_CHECK(!tasks.empty(), ConfigError, "behaviours.tasks: no task");
  for (const auto& [name, t] : tasks) {
    const std::string w = "behaviours.tasks." + name;
    HSM_CHECK(!name.empty() && name != "wait", ConfigError, w, ": reserved or empty task name");
    for (const auto& [ctx, u] : t.utility) {
      HSM_CHECK(labels.Find(ctx).has_value(), ConfigError, w, ".utility: unknown context '", ctx,
                "'");
      HSM_CHECK(std::isfinite(u), ConfigError, w, ".utility.", ctx, " must be finite");
    }
    HSM_CHECK(std::isfinite(t.message_utility) && t.message_utility >= 0, ConfigError, w,
              ".message_utility must be >= 0, got ", t.message_utility);
    HSM_CHECK(!t.is_message() || t.utility.empty(), ConfigError, w,
              ": a message task (message_utility > 0) takes no per-context utility");
    HSM_CHECK(!t.serve.empty(), ConfigError, w, ".serve: needs at least one step");
    HSM_CHECK(t.prepare.empty() || !t.source.empty(), ConfigError, w,
              ".prepare: steps need a source to go to");
    HSM_CHECK(t.source.empty() || !t.item.empty(), ConfigError, w,
              ".source: a source needs an item to fetch");
    for (const auto* steps : {&t.prepare, &t.serve})
      for (const auto& a : *steps) {
        HSM_CHECK(!a.action.empty() && a.action != "go_to", ConfigError, w,
                  ": a step needs an action name other than go_to");
        HSM_CHECK(std::isfinite(a.duration_s) && a.duration_s >= 0, ConfigError, w, ".", a.action,
                  ".duration_s must be >= 0, got ", a.duration_s);
      }
  }
}

Json BehaviourTable::ToJson() const {
  Json ctx = Json::object();
  for (int e = 0; e < labels.size(); ++e)
    ctx[labels.name(e)] = {{"volume", VolumeName(contexts.at(e).volume)},
                           {"interrupt", PriorityName(contexts.at(e).interrupt)}};
  auto steps = [](const std::vector<ActionStep>& v) {
    Json a = Json::array();
    for (const auto& s : v) a.push_back({{"action", s.action}, {"duration_s", s.duration_s}});
    return a;
  };
  Json tk = Json::object();
  for (const auto& [name, t] : tasks)
    tk[name] = {
        {"utility", t.utility}, {"message_utility", t.message_utility}, {"item", t.item},
        {"source", t.source},   {"prepare", steps(t.prepare)},          {"serve", steps(t.serve)}};
  return {{"labels", labels.names()},
          {"disturbance_penalty", disturbance_penalty},
          {"contexts", ctx},
          {"tasks", tk}};
}

namespace {

std::vector<ActionStep> ReadSteps(const Config& c, const std::string& key) {
  std::vector<ActionStep> out;
  for (const Config& s : c.List(key)) {
    ActionStep a;
    HSM_CHECK(s.Get("action", &a.action), ConfigError, s.Where("action"), "missing");
    HSM_CHECK(s.Get("duration_s", &a.duration_s), ConfigError, s.Where("duration_s"), "missing");
    HSM_CHECK(std::isfinite(a.duration_s) && a.duration_s >= 0, ConfigError, s.Where("duration_s"),
              "must be >= 0 seconds, got ", a.duration_s);
    out.push_back(a);
  }
  return out;
}

}  // namespace

BehaviourTable ReadBehaviourTable(const Config& c) {
  BehaviourTable t = BehaviourTable::Thesis();
  std::vector<std::string> labels;
  if (c.Get("labels", &labels)) {
    t.labels = LabelSet(labels);
    HSM_CHECK(t.labels == LabelSet::OfficeContexts() || c.Has("contexts"), ConfigError,
              c.Where("contexts"), "required when labels are not the office contexts");
  }
  c.Get("disturbance_penalty", &t.disturbance_penalty);
  if (c.Has("contexts")) {
    const Config cc = c.Child("contexts");
    std::vector<bool> seen(t.labels.size(), false);
    t.contexts.assign(t.labels.size(), ContextBehaviour{});
    for (const auto& kv : cc.node()) {
      const std::string name = kv.first.as<std::string>();
      auto e = t.labels.Find(name);
      HSM_CHECK(e.has_value(), ConfigError, cc.Where(name), "unknown context (not a label)");
      const Config row = cc.Child(name);
      std::string volume, interrupt;
      HSM_CHECK(row.Get("volume", &volume), ConfigError, row.Where("volume"), "missing");
      HSM_CHECK(row.Get("interrupt", &interrupt), ConfigError, row.Where("interrupt"), "missing");
      t.contexts[*e] = {ParseVolume(volume, row.Where("volume")),
                        ParsePriority(interrupt, row.Where("interrupt"))};
      seen[*e] = true;
    }
    for (int e = 0; e < t.labels.size(); ++e)
      HSM_CHECK(seen[e], ConfigError, cc.Where(t.labels.name(e)), "missing context row");
  }
  if (c.Has("tasks")) {
    const Config tc = c.Child("tasks");
    t.tasks.clear();
    for (const auto& kv : tc.node()) {
      const std::string name = kv.first.as<std::string>();
      const Config s = tc.Child(name);
      TaskSpec task;
      const Config u = s.Child("utility");
      for (const auto& ukv : u.node()) {
        const std::string ctx = ukv.first.as<std::string>();
        HSM_CHECK(t.labels.Find(ctx).has_value(), ConfigError, u.Where(ctx),
                  "unknown context (not a label)");
        double v = 0;
        u.Get(ctx, &v);
        task.utility[ctx] = v;
      }
      s.Get("message_utility", &task.message_utility);
      s.Get("item", &task.item);
      s.Get("source", &task.source);
      task.prepare = ReadSteps(s, "prepare");
      task.serve = ReadSteps(s, "serve");
      t.tasks[name] = task;
    }
  }
  t.Check();
  return t;
}

}  // namespace hsm::planning
