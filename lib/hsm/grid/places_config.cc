#include "hsm/core/config.h"
#include "hsm/core/error.h"
#include "hsm/grid/places.h"

namespace hsm::grid {

PlaceSet LoadPlaces(const std::string& yaml_path) {
  Config c = Config::LoadFile(yaml_path);
  std::vector<Place> list;
  for (const Config& pc : c.List("places")) {
    Place p;
    HSM_CHECK(pc.Get("name", &p.name), ConfigError, pc.Where("name"), "every place needs a name");
    std::vector<double> pose;
    if (pc.Get("pose", &pose)) {
      HSM_CHECK(pose.size() == 3, ConfigError, pc.Where("pose"), "needs [x, y, theta]");
      p.pose = geometry::Pose2{pose[0], pose[1], pose[2]};
    }
    std::vector<std::vector<double>> poly;
    if (pc.Get("polygon", &poly)) {
      for (const auto& v : poly) {
        HSM_CHECK(v.size() == 2, ConfigError, pc.Where("polygon"), "vertices are [x, y]");
        p.polygon.emplace_back(v[0], v[1]);
      }
      HSM_CHECK(p.polygon.size() >= 3, ConfigError, pc.Where("polygon"), "needs >= 3 vertices");
    }
    list.push_back(std::move(p));
  }
  c.Finish();
  HSM_CHECK(!list.empty(), ConfigError, yaml_path, ": no places");
  return PlaceSet::Named(std::move(list));
}

}  // namespace hsm::grid
