# KARD activity -> posture truth, for `hsm eval posture --truth`. Every activity of the data
# appears; null: its frames carry no posture truth (bending or crouching, neither sitting
# nor standing). Standing activities are standing throughout (kicks included: one thigh is
# raised, the person still stands); a sit-down clip starts standing and ends sitting, a
# stand-up clip the reverse (only their first and last frames are scored).
format: hsm.label-mapping
version: 1
labels: [standing, sitting, sitting_down, standing_up]
map:
  phone_call: standing
  drink: standing
  walk: standing
  draw_x: standing
  draw_tick: standing
  horizontal_arm_wave: standing
  high_arm_wave: standing
  two_hand_wave: standing
  hand_clap: standing
  catch_cap: standing
  high_throw: standing
  toss_paper: standing
  forward_kick: standing
  side_kick: standing
  take_umbrella: standing
  bend: null
  sit_down: sitting_down
  stand_up: standing_up
