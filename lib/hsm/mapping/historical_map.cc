#include "hsm/mapping/historical_map.h"

#include <algorithm>
#include <cmath>
#include <complex>
#include <cstring>

#include "hsm/core/distribution.h"
#include "hsm/core/error.h"
#include "hsm/core/limits.h"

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
    : q_(q),
      k_(k),
      o_(o),
      bayes_(o.method == "bayes" && !q.options().spectral()),
      spectral_(q.options().spectral()),
      transition_(transition) {
  o_.Check(k);
  if (spectral_) {
    harmonics_ = q_.options().harmonics();
    orders_ = q_.options().max_components + 1;
  }
}

namespace {

// Offsets in a spectral block (see the header): n, the balance sums, each context's sums, the
// order scores.
struct SpectralLayout {
  int f, k;
  size_t balance() const { return 1; }
  size_t context(int e) const { return 1 + 2 * static_cast<size_t>(f) + e * (1 + 2 * size_t(f)); }
  size_t scores() const { return context(k); }
};

// n alpha_ej of a spectral block b: sum (s_e - mu_e) exp(-i w_j t) = C_ej - mu_e B_j, with c the
// context's sums and j zero-based (harmonic j + 1).
std::complex<double> NAlpha(const float* b, const SpectralLayout& L, const float* c, double mu,
                            int j) {
  const float* bal = b + L.balance();
  return {c[1 + 2 * j] - mu * bal[2 * j], c[2 + 2 * j] - mu * bal[2 * j + 1]};
}

// z[j] = exp(i j theta) for j = 0..n, theta = 2 pi (t + offset) / period folded first so the
// phase keeps its precision for Unix timestamps; by recurrence from one sincos.
void Phasors(const PeriodicityOptions& q, double t, int n, HistoricalMap::Phasor* z) {
  const double x = (t + q.offset_s) / q.period_s;
  const std::complex<double> z1 = std::polar(1.0, 2 * M_PI * (x - std::floor(x)));
  std::complex<double> zj = 1;
  z[0] = {1, 0};
  for (int j = 1; j <= n; ++j) {
    zj *= z1;
    z[j] = {zj.real(), zj.imag()};
  }
}

}  // namespace

size_t HistoricalMap::BlockSize() const {
  if (!spectral_) return static_cast<size_t>(q_.num_slots()) * k_;
  return SpectralLayout{harmonics_, k_}.scores() + orders_;
}

float* HistoricalMap::Block(CellId cell) {
  auto it = index_.find(cell);
  if (it != index_.end()) return data_.data() + it->second;
  const size_t off = data_.size();
  data_.resize(off + BlockSize(), 0.0f);
  if (!spectral_)
    for (int s = 0; s < q_.num_slots(); ++s) data_[off + static_cast<size_t>(s) * k_] = -1.0f;
  index_.emplace(cell, off);
  return data_.data() + off;
}

HistoricalMap::Components HistoricalMap::Strongest(const float* b, int m) const {
  Components out;
  const double n = b[0];
  if (!(n > 0)) return out;
  const SpectralLayout L{harmonics_, k_};
  m = std::min(m, harmonics_);
  out.order = m;
  out.mu.resize(k_);
  out.j.resize(static_cast<size_t>(k_) * m);
  out.alpha.resize(out.j.size());
  // n alpha_ej = sum (s - mu) exp(-i w_j t), ranked by |n alpha|^2 and divided by n when kept:
  // the m largest by insertion into a short list, strongest first (ties: the longer period).
  std::vector<double> best(m);
  std::vector<int> at(m);
  for (int e = 0; e < k_; ++e) {
    const float* c = b + L.context(e);
    const double mu = c[0] / n;
    out.mu[e] = mu;
    int kept = 0;
    for (int j = 0; j < harmonics_; ++j) {
      const double power = std::norm(NAlpha(b, L, c, mu, j));
      if (kept == m && !(power > best[m - 1])) continue;
      int i = kept < m ? kept++ : m - 1;
      for (; i > 0 && power > best[i - 1]; --i) {
        best[i] = best[i - 1];
        at[i] = at[i - 1];
      }
      best[i] = power;
      at[i] = j;
    }
    for (int i = 0; i < m; ++i) {
      const int j = at[i];
      out.j[static_cast<size_t>(e) * m + i] = j + 1;
      out.alpha[static_cast<size_t>(e) * m + i] = NAlpha(b, L, c, mu, j) / n;
      out.j_max = std::max(out.j_max, j + 1);
    }
  }
  return out;
}

void HistoricalMap::Evaluate(const Components& c, const Phasor* z, int m,
                             std::span<double> out) const {
  for (int e = 0; e < k_; ++e) {
    double p = c.mu[e];
    for (int i = 0; i < m; ++i) {  // Re(alpha z) = Re(alpha) Re(z) - Im(alpha) Im(z)
      const size_t at = static_cast<size_t>(e) * c.order + i;
      const Phasor& zj = z[c.j[at]];
      p += 2 * (c.alpha[at].real() * zj.re - c.alpha[at].imag() * zj.im);
    }
    out[e] = std::max(p, o_.floor);
  }
  Normalize(out);
  ApplyFloor(out, o_.floor);
}

void HistoricalMap::UpdateComponents(CellId cell) {
  const float* b = Find(cell);
  Components c = Strongest(b, orders_ - 1);
  if (c.mu.empty()) {
    components_.erase(cell);
    return;
  }
  c.chosen = std::min(ChosenOrder(b), c.order);
  components_[cell] = std::move(c);
}

int HistoricalMap::ChosenOrder(const float* b) const {
  const float* s = b + SpectralLayout{harmonics_, k_}.scores();
  return static_cast<int>(std::max_element(s, s + orders_) - s);  // ties: the fewest components
}

void HistoricalMap::SpectralCommit(CellId cell, double t, std::span<const double> est) {
  float* b = Block(cell);
  const SpectralLayout L{harmonics_, k_};
  Phasor z[kMaxHarmonics + 1];  // [0, F] written below
  Phasors(q_.options(), t, harmonics_, z);
  // Prequential order choice: every order scores the sample before it is learnt (with the
  // components of the sums so far, kept since the cell's last change).
  if (auto it = components_.find(cell); it != components_.end()) {
    const Components& all = it->second;
    const double keep = std::exp(-q_.options().slot_s / q_.options().order_window_s);
    float* score = b + L.scores();
    Scratch pred(k_);
    for (int m = 0; m < orders_; ++m) {
      Evaluate(all, z, std::min(m, all.order), pred.span());
      double ll = 0;
      for (int e = 0; e < k_; ++e) ll += est[e] * std::log(pred[e]);
      score[m] = static_cast<float>(keep * score[m] + ll);
    }
  }
  b[0] += 1.0f;
  float* bal = b + L.balance();
  for (int j = 0; j < harmonics_; ++j) {  // sums of s exp(-i w_j t): the conjugate of z
    bal[2 * j] += static_cast<float>(z[j + 1].re);
    bal[2 * j + 1] -= static_cast<float>(z[j + 1].im);
  }
  for (int e = 0; e < k_; ++e) {
    float* c = b + L.context(e);
    c[0] += static_cast<float>(est[e]);
    for (int j = 0; j < harmonics_; ++j) {
      c[1 + 2 * j] += static_cast<float>(est[e] * z[j + 1].re);
      c[2 + 2 * j] -= static_cast<float>(est[e] * z[j + 1].im);
    }
  }
  UpdateComponents(cell);
}

const float* HistoricalMap::Find(CellId cell) const {
  auto it = index_.find(cell);
  return it == index_.end() ? nullptr : data_.data() + it->second;
}

bool HistoricalMap::Prior(CellId cell, double t, std::span<double> out) const {
  if (spectral_) {  // the cached components alone (they exist for every cell with samples)
    auto it = components_.find(cell);
    if (it == components_.end()) return false;
    const Components& c = it->second;
    Phasor z[kMaxHarmonics + 1];  // [0, j_max] written
    Phasors(q_.options(), t, c.j_max, z);
    Evaluate(c, z, c.chosen, out);
    return true;
  }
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

void HistoricalMap::Commit(CellId cell, int slot, double t, std::span<const double> est) {
  if (spectral_) {
    SpectralCommit(cell, t, est);
    return;
  }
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
    Commit(cell, q_.Slot(t), t, estimate);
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
    // A slot visit's sample time is the middle of its slot.
    const double mid = (static_cast<double>(p.abs_slot) + 0.5) * q_.options().slot_s;
    Commit(c, p.slot, mid - q_.options().offset_s, p.sum);
  }
  pending_.clear();
}

void HistoricalMap::Merge(const HistoricalMap& other) {
  HSM_CHECK(other.k_ == k_ && other.q_.options() == q_.options() && other.o_.method == o_.method,
            ConfigError, "cannot merge historical maps of different periodicity or method");
  std::vector<CellId> cells;
  for (const auto& kv : other.index_) cells.push_back(kv.first);
  std::sort(cells.begin(), cells.end());
  std::vector<double> p(k_);
  for (CellId c : cells) {
    const float* src = other.Find(c);
    if (spectral_) {  // every sum adds, and so do the order scores
      float* dst = Block(c);
      for (size_t i = 0; i < BlockSize(); ++i) dst[i] += src[i];
      UpdateComponents(c);
      continue;
    }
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
  if (spectral_) {  // cells with samples
    for (size_t i = 0; i < data_.size(); i += BlockSize())
      if (data_[i] > 0) ++n;
    return n;
  }
  for (size_t i = 0; i < data_.size(); i += k_)
    if (data_[i] >= 0) ++n;
  return n;
}

double HistoricalMap::BytesPerObservedCell() const {
  // One block of floats, plus an unordered_map node (key, offset, next pointer, hash) and bucket.
  const double node = sizeof(CellId) + sizeof(size_t) + 2 * sizeof(void*) + sizeof(void*);
  double bytes = static_cast<double>(BlockSize()) * sizeof(float) + node;
  if (spectral_)  // the components cache at the largest order: mu, j and alpha, and its node
    bytes += sizeof(Components) + node +
             k_ * (sizeof(double) + (orders_ - 1) * (sizeof(int) + sizeof(std::complex<double>)));
  return bytes;
}

Json PeaksToJson(const std::vector<SpectralPeak>& peaks) {
  Json out = Json::array();
  for (const auto& p : peaks) out.push_back({{"period_h", p.period_s / 3600}, {"share", p.share}});
  return out;
}

std::string HistoricalMap::PriorLabel(double t) const {
  if (spectral_) return q_.name();
  return q_.name() + " " + q_.SlotLabel(q_.Slot(t));
}

int HistoricalMap::SpectralOrder(CellId cell) const {
  const float* b = spectral_ ? Find(cell) : nullptr;
  return b && b[0] > 0 ? ChosenOrder(b) : -1;
}

std::vector<SpectralPeak> HistoricalMap::Peaks(const CellId* cell, int max_peaks) const {
  if (!spectral_) return {};
  const SpectralLayout L{harmonics_, k_};
  std::vector<double> power(harmonics_, 0.0);
  auto add = [&](const float* b) {
    const double n = b[0];
    if (!(n > 0)) return;
    for (int e = 0; e < k_; ++e) {
      const float* c = b + L.context(e);
      const double mu = c[0] / n;
      for (int j = 0; j < harmonics_; ++j) {
        power[j] += std::norm(NAlpha(b, L, c, mu, j)) / n;  // n |alpha|^2
      }
    }
  };
  if (cell) {
    if (const float* b = Find(*cell)) add(b);
  } else {  // in cell order: the sums do not depend on the hash map's order
    std::vector<std::pair<CellId, size_t>> cells(index_.begin(), index_.end());
    std::sort(cells.begin(), cells.end());
    for (const auto& [c, off] : cells) add(data_.data() + off);
  }
  double total = 0;
  for (double v : power) total += v;
  std::vector<SpectralPeak> peaks;
  if (!(total > 0)) return peaks;
  const double period = q_.options().period_s;
  for (int j = 0; j < harmonics_; ++j) {
    const double left = j > 0 ? power[j - 1] : 0, right = j + 1 < harmonics_ ? power[j + 1] : 0;
    if (!(power[j] > left && power[j] >= right)) continue;
    // The vertex of the parabola through the amplitudes of the peak and its neighbours, at most
    // half a harmonic away.
    const double l = std::sqrt(left), c = std::sqrt(power[j]), r = std::sqrt(right);
    const double curv = l - 2 * c + r;
    const double shift = curv < 0 ? std::clamp(0.5 * (l - r) / curv, -0.5, 0.5) : 0.0;
    peaks.push_back({period / (j + 1 + shift), power[j] / total});
  }
  std::stable_sort(peaks.begin(), peaks.end(),
                   [](const SpectralPeak& a, const SpectralPeak& b) { return a.share > b.share; });
  if (static_cast<int>(peaks.size()) > max_peaks) peaks.resize(std::max(0, max_peaks));
  return peaks;
}

Json HistoricalMap::ToJson(const std::function<std::string(CellId)>& name, bool packed) const {
  Json cells = Json::object();
  std::vector<CellId> ids;
  for (const auto& kv : index_) ids.push_back(kv.first);
  std::sort(ids.begin(), ids.end());
  size_t done = 0;
  for (CellId c : ids) {
    if ((++done & 1023) == 0)
      CheckMemory(internal::Concat("writing the ", q_.name(), " map (", done, " of ", ids.size(),
                                   " places)"));
    const float* b = Find(c);
    if (packed && spectral_) {  // the whole block, float after float (little-endian)
      const auto* bytes = reinterpret_cast<const uint8_t*>(b);
      cells[name(c)] =
          Json::binary(std::vector<uint8_t>(bytes, bytes + sizeof(float) * BlockSize()));
      continue;
    }
    if (packed) {  // a bit per slot (observed: 1, slot 0 the lowest bit), then those slots' floats
      const int n = q_.num_slots();
      std::vector<uint8_t> bytes((n + 7) / 8, 0);
      for (int sl = 0; sl < n; ++sl) {
        const float* v = b + static_cast<size_t>(sl) * k_;
        if (v[0] < 0) continue;
        bytes[sl / 8] |= static_cast<uint8_t>(1u << (sl % 8));
        const auto* vb = reinterpret_cast<const uint8_t*>(v);
        bytes.insert(bytes.end(), vb, vb + sizeof(float) * k_);
      }
      cells[name(c)] = Json::binary(std::move(bytes));
      continue;
    }
    if (spectral_) {  // the block's sums as one array (see the layout in the header)
      cells[name(c)] = std::vector<float>(b, b + BlockSize());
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
  Json pj = {{"name", po.name},
             {"period_s", po.period_s},
             {"slot_s", po.slot_s},
             {"offset_s", po.offset_s}};
  if (spectral_) {
    pj["kind"] = po.kind;
    pj["harmonics"] = harmonics_;
    pj["max_components"] = po.max_components;
  }
  Json out = {{"periodicity", pj}, {"method", o_.method}, {"cells", cells}, {"pending", pend}};
  // Files before this packing held every slot of a packed slot map; they have no "packing".
  if (packed && !spectral_) out["packing"] = "observed slots";
  return out;
}

void HistoricalMap::FromJson(const Json& j, const std::function<CellId(const std::string&)>& id,
                             const std::string& where) {
  try {
    const auto& pj = j.at("periodicity");
    HSM_CHECK(pj.at("name").get<std::string>() == q_.name() &&
                  pj.at("period_s").get<double>() == q_.options().period_s &&
                  pj.at("slot_s").get<double>() == q_.options().slot_s &&
                  pj.at("offset_s").get<double>() == q_.options().offset_s &&
                  pj.value("kind", std::string("slots")) == q_.options().kind &&
                  (!spectral_ || (pj.at("harmonics").get<int>() == harmonics_ &&
                                  pj.at("max_components").get<int>() == orders_ - 1)),
              DataError, where, ": historical map '", pj.at("name").get<std::string>(),
              "' does not match the configured periodicity '", q_.name(), "'");
    HSM_CHECK(j.at("method").get<std::string>() == o_.method, DataError, where,
              ": historical map method ", j.at("method").get<std::string>(),
              " differs from the config's ", o_.method);
    for (const auto& [cname, slots] : j.at("cells").items()) {
      float* b = Block(id(cname));
      const size_t size = BlockSize();
      if (slots.is_binary() && !spectral_ &&
          j.value("packing", std::string()) == "observed slots") {
        const auto& bytes = slots.get_binary();
        const int n = q_.num_slots();
        const size_t bitmap = (n + 7) / 8, slot_bytes = sizeof(float) * k_;
        HSM_CHECK(bytes.size() >= bitmap, DataError, where, ": cell ", cname, " packs ",
                  bytes.size(), " bytes, fewer than its ", bitmap, "-byte slot bitmap");
        size_t at = bitmap;
        for (int sl = 0; sl < n; ++sl) {
          if (!(bytes[sl / 8] >> (sl % 8) & 1)) continue;
          HSM_CHECK(at + slot_bytes <= bytes.size(), DataError, where, ": cell ", cname,
                    " packs fewer slots than its bitmap names");
          float* v = b + static_cast<size_t>(sl) * k_;
          std::memcpy(v, bytes.data() + at, slot_bytes);
          at += slot_bytes;
          for (int e = 0; e < k_; ++e)
            HSM_CHECK(std::isfinite(v[e]) && v[e] >= 0, DataError, where, ": cell ", cname,
                      " slot ", sl, " holds a value that is negative or not finite");
        }
        HSM_CHECK(at == bytes.size(), DataError, where, ": cell ", cname,
                  " packs more bytes than its bitmap names");
        continue;
      }
      if (slots.is_binary() || spectral_) {
        if (slots.is_binary()) {
          const auto& bytes = slots.get_binary();
          HSM_CHECK(bytes.size() == sizeof(float) * size, DataError, where, ": cell ", cname,
                    " packs ", bytes.size(), " bytes, not ", size, " floats");
          std::memcpy(b, bytes.data(), bytes.size());
        } else {
          const auto v = slots.get<std::vector<float>>();
          HSM_CHECK(v.size() == size, DataError, where, ": cell ", cname, " has ", v.size(),
                    " values, not ", size);
          std::copy(v.begin(), v.end(), b);
        }
        for (size_t e = 0; e < size; ++e) {
          HSM_CHECK(std::isfinite(b[e]), DataError, where, ": cell ", cname,
                    " holds a value that is not finite");
        }
        if (spectral_) {
          HSM_CHECK(b[0] >= 0, DataError, where, ": cell ", cname, " has a negative sample count");
          UpdateComponents(id(cname));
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
