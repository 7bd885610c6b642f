# Florence 3D activity -> posture truth, for `hsm eval posture --truth`. Every activity of the data
# appears; null: its frames carry no posture truth (bending or crouching, neither sitting
# nor standing). Standing activities are standing throughout; a sit-down clip starts standing and ends sitting, a
# stand-up clip the reverse (only their first and last frames are scored).
format: hsm.label-mapping
version: 1
labels: [standing, sitting, sitting_down, standing_up]
map:
  wave: standing
  answer_phone: standing
  clap: standing
  drink_from_bottle: standing
  read_watch: standing
  bow: null
  tight_lace: null
  sit_down: sitting_down
  stand_up: standing_up
