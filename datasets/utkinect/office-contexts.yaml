# UTKinect-Action3D activity -> office context (project decision, see README.md here).
format: hsm.label-mapping
version: 1
labels: [concentrating, tired, relaxed, napping, social, neutral]
map:
  # Walking, also with a box in one's arms: moving through the office, no particular context.
  walk: neutral
  carry: neutral
  # Waving and clapping: addressed to other people.
  wave_hands: social
  clap_hands: social
  # Handling objects: no office meaning.
  pick_up: null
  throw: null
  push: null
  pull: null
  # Transitions between sitting and standing, not a context.
  sit_down: null
  stand_up: null
