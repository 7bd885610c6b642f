# Mapping config of the demo (scripts/demo.sh) on the generated office: every key not set here
# keeps the default listed in configs/mapping.yaml.
mapping:
  observation:
    # Each person's evidence reaches the grid cells within this radius (eq. 2.1's R).
    nearby_radius_m: 0.6
    # A place the camera sees with nobody in it is evidence for "neutral" (thesis §2.1: "not
    # people present"); the other contexts keep a little mass so a missed detection is not fatal.
    empty_cell: {neutral: 0.75, concentrating: 0.05, tired: 0.05, relaxed: 0.05, napping: 0.05, social: 0.05}
