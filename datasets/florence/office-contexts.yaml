# Florence 3D Actions activity -> office context (project decision, see README.md here).
format: hsm.label-mapping
version: 1
labels: [concentrating, tired, relaxed, napping, social, neutral]
map:
  # Gestures addressed to other people: greeting, a phone conversation, applause, a bow.
  wave: social
  answer_phone: social
  clap: social
  bow: social
  # A drink from a bottle: a break (the thesis' "relaxed, drinking").
  drink_from_bottle: relaxed
  # Looking down at something held in front (the watch): the pose of reading, the thesis'
  # concentrating example (Fig. 4-11 "concentrating, reading").
  read_watch: concentrating
  # Tying a shoe lace: no office meaning.
  tight_lace: null
  # Transitions between sitting and standing, not a context.
  sit_down: null
  stand_up: null
