# The skeleton pipeline: hsm extract skeleton, hsm train skeleton, hsm classify. Every key with
# its default (a test checks that this file equals the built-in defaults).

skeleton_features:
  # Speed (thesis eq. 2.13's |v|): torso displacement over this trailing window, seconds.
  speed_window_s: 0.5
  # Sitting vs standing: legs (sitting when the thighs, hip -> knee, point more than
  # sitting_thigh_angle_deg from "down"; standing thighs measure 5-16 degrees and seated ones
  # 52-87 in KARD, Florence and UTKinect; 45 is the midpoint of hanging and level, not fitted)
  # or head_height (the thesis: the head's height above the lower foot below
  # sitting_head_height_mm, also the fallback for frames whose legs are not confident).
  posture_rule: legs
  sitting_thigh_angle_deg: 45
  # Head height above the lower foot (along "up") below which a person is sitting, mm. KARD and
  # Florence: ~1,450-1,530 standing, ~1,060-1,130 sitting; UTKinect 1,530-1,660 and ~1,300.
  sitting_head_height_mm: 1350
  # "up" of each sequence: hint (the data set's y axis) or legs (mean shank direction, for a
  # tilted camera); estimates further than up_max_tilt_deg from the hint fall back to it.
  up: hint
  up_max_tilt_deg: 45
  # Joints with lower confidence make a frame invalid (CAD-60 flags lost joints with 0).
  min_confidence: 0.5
  # The quantised feature set: hand distance r in two intervals split here, mm.
  r_split_mm: 400

skeleton_train:
  # thesis (the 9 values of Fig. 4-11), quantised (§2.4.1 bins, one-hot), cartesian (the hands
  # as body-frame xyz) or windowed (cartesian plus each hand coordinate's min and max and the
  # mean speed over the trailing window_s of the sequence: what the hands did lately).
  feature_set: thesis
  # The windowed feature set's trailing window, seconds (> 0).
  window_s: 1.0
  # posture: separate sitting and standing models (thesis §4.1.2.4) plus a joint model that
  # serves a posture without enough training frames; joint: one model only.
  models: posture
  # Train on every n-th frame of each sequence (consecutive frames at 30 Hz are near copies);
  # 0 = auto: the smallest stride that leaves at most auto_max_train_frames (RBF-SVM training
  # time grows with the square of the frames; on KARD stride 5 and 10 give the same accuracy).
  frame_stride: 0
  auto_max_train_frames: 4000
  # (C, gamma) grid searched by person-grouped inner cross-validation on standardised features.
  grid:
    c: [1, 10, 100]
    gamma: [0.03, 0.1, 0.3, 1]
  inner_folds: 3
  # Fixed (C, gamma) instead of the search: set both.
  c: null
  gamma: null
  # Probability calibration on person-held-out decision values (multinomial logistic).
  calibration_folds: 5
  calibrate: true
  calibration_l2: 0.01
  # A posture with fewer training frames (or one class) is served by the joint model.
  min_posture_frames: 30
  # Leave-frames-out protocol: held-out share and repeats.
  lfo_test_fraction: 0.2
  lfo_repeats: 10

classify:
  # Smoothed evidence: mean of the per-frame distributions over this trailing window, seconds.
  window_s: 1.0
  # One smoothed record per track every this many seconds (0: every frame).
  every_s: 1.0
  # Evidence source name in the observation log (fusion.source_weights keys it).
  source: skeleton
  # posture (route by sitting / standing) or joint.
  system: posture
