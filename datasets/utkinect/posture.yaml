# UTKinect activity -> posture truth, for `hsm eval posture --truth`. Every activity of the data
# appears; null: its frames carry no posture truth (bending or crouching, neither sitting
# nor standing). Standing activities are standing throughout; a sit-down clip starts standing and ends sitting, a
# stand-up clip the reverse (only their first and last frames are scored).
format: hsm.label-mapping
version: 1
labels: [standing, sitting, sitting_down, standing_up]
map:
  walk: standing
  carry: standing
  wave_hands: standing
  clap_hands: standing
  throw: standing
  push: standing
  pull: standing
  pick_up: null
  sit_down: sitting_down
  stand_up: standing_up
