#include "hsm/mapping/historical_map.h"

#include <algorithm>
#include <cmath>
#include <cstring>

#include "hsm/core/distribution.h"
#include "hsm/core/error.h"

namespace hsm::mapping {

void HistoricalOptions::Check(int k) const {
  HSM_CHECK(method == "bayes" || method == "dirichlet", ConfigError,
            "historical.method must be bayes or dirichlet, got '", method, "'");
  HSM_CHECK(commit == "slot" || commit == "observation", ConfigError,
            "historical.commit must be slot or observation, got '", commit, "'");
  HSM_CHECK(learning_rate > 0 && std::isfinite(learning_rate), ConfigError,
            "historical.learning_rate must be > 0, got ", learning_rate);
  HSM_CHECK(floor >= 0 && floor * k < 1, ConfigError, "historical.floor must be in [0, 1/K), got ",
            floor);
  HSM_CHECK(forgetting > 0 && forgetting <= 1, ConfigError,
            "historical.forgetting must be in (0, 1], got ", forgetting);
  HSM_CHECK(prior_count > 0 && std::isfinite(prior_count), ConfigError,
            "historical.prior_count must be > 0, got ", prior_count);
}

HistoricalMap::HistoricalMap(const Periodicity& q, int k, const HistoricalOptions& o,
                             const TransitionModel* transition)
    : q_(q), k_(k), o_(o), bayes_(o.method == "bayes"), transition_(transition) {
  o_.Check(k);
}

float* HistoricalMap::Block(CellId cell) {
  auto it = index_.find(cell);
  if (it != index_.end()) return data_.data() + it->second;
  const size_t off = data_.size();
  const size_t n = static_cast<size_t>(q_.num_slots()) * k_;
  data_.resize(off + n, 0.0f);
  for (int s = 0; s < q_.num_slots(); ++s) data_[off + static_cast<size_t>(s) * k_] = -1.0f;
  index_.emplace(cell, off);
  return data_.data() + off;
}

const float* HistoricalMap::Find(CellId cell) const {
  auto it = index_.find(cell);
  return it == index_.end() ? nullptr : data_.data() + it->second;
}

bool HistoricalMap::Prior(CellId cell, double t, std::span<double> out) const {
  const float* b = Find(cell);
  if (!b) return false;
  const float* v = b + static_cast<size_t>(q_.Slot(t)) * k_;
  if (v[0] < 0) return false;
  if (bayes_) {
    for (int e = 0; e < k_; ++e) out[e] = v[e];
  } else {
    for (int e = 0; e < k_; ++e) out[e] = v[e] + o_.prior_count;
    Normalize(out);
    ApplyFloor(out, o_.floor);
  }
  return true;
}

void HistoricalMap::Commit(CellId cell, int slot, std::span<const double> est) {
  float* v = Block(cell) + static_cast<size_t>(slot) * k_;
  Scratch scratch(k_);
  double* p = scratch.data();
  std::span<double> ps = scratch.span();
  if (bayes_) {
    // Eq. 2.17: P(M) = eta P(E)^gamma sum_e P(M | M^ = e) P(M^ = e); an unseen slot starts
    // uniform.
    if (v[0] < 0) {
      for (int e = 0; e < k_; ++e) p[e] = 1.0 / k_;
    } else {
      for (int e = 0; e < k_; ++e) p[e] = v[e];
    }
    transition_->Predict(ps, ps);
    for (int e = 0; e < k_; ++e)
      p[e] *= o_.learning_rate == 1.0 ? est[e] : std::pow(est[e], o_.learning_rate);
    Normalize(ps);
    ApplyFloor(ps, o_.floor);
    for (int e = 0; e < k_; ++e) v[e] = static_cast<float>(p[e]);
  } else {
    const double keep = v[0] < 0 ? 0.0 : o_.forgetting;
    for (int e = 0; e < k_; ++e) v[e] = static_cast<float>(keep * v[e] + o_.learning_rate * est[e]);
  }
}

void HistoricalMap::Update(CellId cell, double t, std::span<const double> estimate) {
  if (o_.commit == "observation") {
    Commit(cell, q_.Slot(t), estimate);
    return;
  }
  Advance(t);
  Pending& p = pending_[cell];
  if (p.n == 0) {
    p.slot = q_.Slot(t);
    p.abs_slot = q_.AbsoluteSlot(t);
    p.sum.assign(k_, 0.0);
  }
  for (int e = 0; e < k_; ++e) p.sum[e] += estimate[e];
  ++p.n;
  pending_abs_slot_ = p.abs_slot;
}

void HistoricalMap::Advance(double t) {
  if (pending_.empty() || q_.AbsoluteSlot(t) == pending_abs_slot_) return;
  FlushAll();
}

void HistoricalMap::FlushAll() {
  // Commit in cell order so the result does not depend on hash-map iteration order.
  std::vector<CellId> cells;
  cells.reserve(pending_.size());
  for (const auto& kv : pending_) cells.push_back(kv.first);
  std::sort(cells.begin(), cells.end());
  for (CellId c : cells) {
    Pending& p = pending_[c];
    for (double& v : p.sum) v /= p.n;
    Commit(c, p.slot, p.sum);
  }
  pending_.clear();
}

void HistoricalMap::Merge(const HistoricalMap& other) {
  HSM_CHECK(
      other.k_ == k_ && other.q_.num_slots() == q_.num_slots() && other.o_.method == o_.method,
      ConfigError, "cannot merge historical maps of different periodicity or method");
  std::vector<CellId> cells;
  for (const auto& kv : other.index_) cells.push_back(kv.first);
  std::sort(cells.begin(), cells.end());
  std::vector<double> p(k_);
  for (CellId c : cells) {
    const float* src = other.Find(c);
    for (int s = 0; s < q_.num_slots(); ++s) {
      const float* sv = src + static_cast<size_t>(s) * k_;
      if (sv[0] < 0) continue;
      float* dv = Block(c) + static_cast<size_t>(s) * k_;
      if (dv[0] < 0) {
        std::copy(sv, sv + k_, dv);
      } else if (o_.method == "dirichlet") {
        for (int e = 0; e < k_; ++e) dv[e] += sv[e];
      } else {
        for (int e = 0; e < k_; ++e) p[e] = static_cast<double>(dv[e]) * sv[e];
        Normalize(p);
        ApplyFloor(p, o_.floor);
        for (int e = 0; e < k_; ++e) dv[e] = static_cast<float>(p[e]);
      }
    }
  }
}

std::vector<CellId> HistoricalMap::Cells() const {
  std::vector<CellId> v;
  for (const auto& kv : index_) v.push_back(kv.first);
  for (const auto& kv : pending_) v.push_back(kv.first);
  std::sort(v.begin(), v.end());
  v.erase(std::unique(v.begin(), v.end()), v.end());
  return v;
}

size_t HistoricalMap::slot_count() const {
  size_t n = 0;
  for (size_t i = 0; i < data_.size(); i += k_)
    if (data_[i] >= 0) ++n;
  return n;
}

double HistoricalMap::BytesPerObservedCell() const {
  // One block of floats, plus an unordered_map node (key, offset, next pointer, hash) and bucket.
  const double node = sizeof(CellId) + sizeof(size_t) + 2 * sizeof(void*) + sizeof(void*);
  return static_cast<double>(q_.num_slots()) * k_ * sizeof(float) + node;
}

Json HistoricalMap::ToJson(const std::function<std::string(CellId)>& name, bool packed) const {
  Json cells = Json::object();
  std::vector<CellId> ids;
  for (const auto& kv : index_) ids.push_back(kv.first);
  std::sort(ids.begin(), ids.end());
  for (CellId c : ids) {
    const float* b = Find(c);
    if (packed) {  // the whole block, float after float (little-endian), unobserved slots too
      const auto* bytes = reinterpret_cast<const uint8_t*>(b);
      cells[name(c)] = Json::binary(std::vector<uint8_t>(
          bytes, bytes + sizeof(float) * static_cast<size_t>(q_.num_slots()) * k_));
      continue;
    }
    Json slots = Json::object();
    for (int s = 0; s < q_.num_slots(); ++s) {
      const float* v = b + static_cast<size_t>(s) * k_;
      if (v[0] < 0) continue;
      slots[std::to_string(s)] = std::vector<float>(v, v + k_);
    }
    cells[name(c)] = std::move(slots);
  }
  Json pend = Json::array();
  std::vector<CellId> pc;
  for (const auto& kv : pending_) pc.push_back(kv.first);
  std::sort(pc.begin(), pc.end());
  for (CellId c : pc) {
    const Pending& p = pending_.at(c);
    pend.push_back({{"cell", name(c)},
                    {"slot", p.slot},
                    {"abs_slot", p.abs_slot},
                    {"sum", p.sum},
                    {"n", p.n}});
  }
  const auto& po = q_.options();
  return {{"periodicity",
           {{"name", po.name},
            {"period_s", po.period_s},
            {"slot_s", po.slot_s},
            {"offset_s", po.offset_s}}},
          {"method", o_.method},
          {"cells", cells},
          {"pending", pend}};
}

void HistoricalMap::FromJson(const Json& j, const std::function<CellId(const std::string&)>& id,
                             const std::string& where) {
  try {
    const auto& pj = j.at("periodicity");
    HSM_CHECK(pj.at("name").get<std::string>() == q_.name() &&
                  pj.at("period_s").get<double>() == q_.options().period_s &&
                  pj.at("slot_s").get<double>() == q_.options().slot_s &&
                  pj.at("offset_s").get<double>() == q_.options().offset_s,
              DataError, where, ": historical map '", pj.at("name").get<std::string>(),
              "' does not match the configured periodicity '", q_.name(), "'");
    HSM_CHECK(j.at("method").get<std::string>() == o_.method, DataError, where,
              ": historical map method ", j.at("method").get<std::string>(),
              " differs from the config's ", o_.method);
    for (const auto& [cname, slots] : j.at("cells").items()) {
      float* b = Block(id(cname));
      if (slots.is_binary()) {
        const auto& bytes = slots.get_binary();
        HSM_CHECK(bytes.size() == sizeof(float) * static_cast<size_t>(q_.num_slots()) * k_,
                  DataError, where, ": cell ", cname, " packs ", bytes.size(), " bytes, not ",
                  q_.num_slots(), " slots of ", k_, " floats");
        std::memcpy(b, bytes.data(), bytes.size());
        for (size_t e = 0; e < static_cast<size_t>(q_.num_slots()) * k_; ++e) {
          HSM_CHECK(std::isfinite(b[e]), DataError, where, ": cell ", cname,
                    " holds a value that is not finite");
        }
        continue;
      }
      for (const auto& [sname, vals] : slots.items()) {
        const int s = std::stoi(sname);
        HSM_CHECK(s >= 0 && s < q_.num_slots() && static_cast<int>(vals.size()) == k_, DataError,
                  where, ": bad slot ", sname, " of cell ", cname);
        for (int e = 0; e < k_; ++e) b[static_cast<size_t>(s) * k_ + e] = vals[e].get<float>();
      }
    }
    for (const auto& pj2 : j.at("pending")) {
      Pending p;
      p.slot = pj2.at("slot").get<int>();
      p.abs_slot = pj2.at("abs_slot").get<long long>();
      p.sum = pj2.at("sum").get<std::vector<double>>();
      p.n = pj2.at("n").get<int>();
      HSM_CHECK(static_cast<int>(p.sum.size()) == k_ && p.n > 0, DataError, where,
                ": bad pending entry");
      pending_abs_slot_ = p.abs_slot;
      pending_[id(pj2.at("cell").get<std::string>())] = std::move(p);
    }
  } catch (const Json::exception& e) {
    throw DataError(where + ": bad historical map: " + e.what());
  } catch (const std::logic_error& e) {
    throw DataError(where + ": bad historical map: " + e.what());
  }
}

}  // namespace hsm::mapping
