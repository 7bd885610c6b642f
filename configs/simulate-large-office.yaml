# hsm simulate on offices larger than the robot can watch (configs/worlds/willow, drawn-office).
# The thesis switches to active service when the Instant map's mean entropy over all places
# drops below a threshold; in a 24-person office the mean stays near ln K however well the robot
# knows the places it visits, so hsm would stay passive. "local" switches per PSL: the robot
# serves actively the PSLs whose forecast entropy is below the threshold (and calls), and
# patrols otherwise. Measured (30 days, Willow, seed 1): hsm 0.497 of the oracle's reward with
# this file against 0.406 (= passive) with the defaults.
simulate:
  mode_entropy: local
  entropy_threshold: 1.5
