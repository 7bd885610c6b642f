# KARD activity -> office context. KARD (Gaglio et al., IEEE THMS 2015) records 18 actions of
# 10 people standing in front of a Kinect; none of them is an office context, so every line
# below is a project decision, written down here (see README.md in this folder). Load it with
# `hsm train skeleton --mapping`; every activity of the data must appear, null excludes it.
format: hsm.label-mapping
version: 1
labels: [concentrating, tired, relaxed, napping, social, neutral]
map:
  # Talking to someone on the phone: a conversation (the issue's example).
  phone_call: social
  # Having a drink: a break (the thesis' "relaxed, drinking" pose of Fig. 4-11).
  drink: relaxed
  # Walking across the room: no particular context (the thesis' "neutral, normal walking").
  walk: neutral
  # Drawing a cross / a tick on a board in front of oneself: focused work at a whiteboard.
  draw_x: concentrating
  draw_tick: concentrating
  # Waving at and clapping for someone: greeting and applause are addressed to other people.
  horizontal_arm_wave: social
  high_arm_wave: social
  two_hand_wave: social
  hand_clap: social
  # Sport or handling objects: no office meaning.
  catch_cap: null
  high_throw: null
  toss_paper: null
  forward_kick: null
  side_kick: null
  take_umbrella: null
  bend: null
  # Transitions between sitting and standing, not a context.
  sit_down: null
  stand_up: null
