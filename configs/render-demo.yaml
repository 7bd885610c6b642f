# hsm render for the demo and the workflow's rendered KARD set: the camera 1.3 m above the
# floor (a service robot's head height), so that two people 2.3 m apart are both in view from
# 1.5 m. The other camera and render keys keep their defaults (docs/configuration.md).
camera:
  height_m: 1.3
