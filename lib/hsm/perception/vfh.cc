#include "hsm/perception/vfh.h"

#include "hsm/core/error.h"
#include "hsm/core/plugin.h"

namespace hsm::perception {

void VfhOptions::Check() const {
  if (!(normal_radius_m > 0)) throw ConfigError("vfh.normal_radius_m must be > 0");
  if (max_points < 10) throw ConfigError("vfh.max_points must be >= 10");
}

Json VfhOptions::ToJson() const {
  return {{"normal_radius_m", normal_radius_m}, {"max_points", max_points}};
}

VfhOptions VfhOptions::FromJson(const Json& j) {
  VfhOptions o;
  o.normal_radius_m = j.value("normal_radius_m", o.normal_radius_m);
  o.max_points = j.value("max_points", o.max_points);
  o.Check();
  return o;
}

std::vector<float> ComputeVfh(const io::PointCloud& view, const VfhOptions& o,
                              const std::string& name) {
  o.Check();
  std::vector<size_t> on;
  for (size_t i = 0; i < view.size(); ++i) {
    if (view.Valid(i) && (view.label.empty() || view.label[i] != 0)) on.push_back(i);
  }
  HSM_CHECK(on.size() >= 10, DataError, name,
            ": VFH needs at least 10 object points, the view has ", on.size());
  const size_t step = (on.size() + o.max_points - 1) / o.max_points;
  std::vector<float> xyz;
  for (size_t k = 0; k < on.size(); k += step) {
    xyz.insert(xyz.end(), &view.xyz[3 * on[k]], &view.xyz[3 * on[k]] + 3);
  }
  using Vfh = int (*)(const float*, int, double, float*, char*, size_t);
  static const Vfh vfh = [] {
    const PluginLibrary lib =
        OpenPlugin(kPclPlugin, kPclPluginVersion, kPclPluginInterface, "VFH descriptors");
    return PluginFunction<Vfh>(lib, "hsm_pcl_vfh");
  }();
  std::vector<float> out(kVfhSize);
  char err[512] = {};
  const int r = vfh(xyz.data(), static_cast<int>(xyz.size() / 3), o.normal_radius_m, out.data(),
                    err, sizeof err);
  HSM_CHECK(r == kVfhSize, DataError, name, ": VFH (PCL): ", err);
  return out;
}

}  // namespace hsm::perception
