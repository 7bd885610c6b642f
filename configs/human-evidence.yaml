# hsm scene evidence (hsm extract groups --config): every key with its default. Unknown keys are
# errors. Equation numbers are the thesis' (reference/thesis.md, §2.2, §2.3.3, §2.5).
human_evidence:
  nearby_radius_m: 1.5         # R of eq. 2.1: people and objects within R (and in sight) count
  unknown_blocks: false        # unknown map cells block the line of sight too
  object_support_m: 0.8        # obstacle cells this near an object (its desk) do not hide it
  proximity:                   # eq. 2.3 / 2.4 (sigma = the Gaussians' standard deviation)
    sigma_d_m: 1.0             # distance scale, metres
    sigma_a_rad: 0.7853981633974483  # angular scale, radians (pi / 4)
  line_cover:                  # N_line of eq. 2.15 (minimum line cover)
    tolerance_m: 0.3           # delta: a person within this distance of a line lies on it
    exact_max_people: 32       # exact branch and bound up to this many people in NR (<= 64)
    node_limit: 100000         # search nodes before the best cover found is used (exact: false)
  sources:                     # evidence source names written to the observation log
    mprox: H.mprox             # eq. 2.14
    ord: H.ord                 # eq. 2.15
    maxprox: H.maxprox         # hsm: the person's own best partner (inner term of eq. 2.14)
    object_prefix: "L."        # eq. 2.12: one source per object class, e.g. L.monitor
# Thesis Table 2-1: the contexts each object class relates to. `hsm extract groups --objects`
# turns it into a default eq. 2.5 model per class (logistic.json beside the evidence): slope w on
# the related contexts, 0 on the others, threshold b; `hsm fit-logistic` replaces it with one
# fitted on labelled data. oriented: the object has a facing side (eq. 2.3), else eq. 2.4.
# detected_as: what detectors call the class (hsm extract objects: the plane rules' "table",
# the categories of a recognition model), so their objects.jsonl is read with no conversion.
object_contexts:
  slope: 4.0
  threshold: 0.5
  classes:
    meeting_table: {contexts: [concentrating, tired]}
    desk: {contexts: [concentrating, tired], detected_as: [table]}
    projector_screen: {contexts: [concentrating, tired], oriented: true}
    cubicle: {contexts: [concentrating, tired]}
    monitor: {contexts: [concentrating, tired], oriented: true}
    laptop: {contexts: [concentrating, tired], oriented: true}
    keyboard: {contexts: [concentrating, tired], oriented: true}
    calculator: {contexts: [concentrating, tired]}
    notebook: {contexts: [concentrating, tired]}
    binder: {contexts: [concentrating, tired]}
    sofa: {contexts: [relaxed, social]}
    fruit: {contexts: [relaxed], detected_as: [apple, banana]}
    drink: {contexts: [relaxed, social], detected_as: [can, cup, mug, bottle]}  # soda, beer
# Conversational-group (F-formation) detection (perception/group_detection.h): the parameters
# chosen by leave-one-set-out cross-validation (hsm eval groups) on Coffee Break, GDet, Synthetic.
group_detection:
  method: ospace               # ospace (o-space voting, GCFF-style) or proximity (eq. 2.3 links)
  proximity:                   # method proximity: eq. 2.3
    sigma_d_m: 1.0             # distance scale, metres
    sigma_a_rad: 3.141592653589793  # angular scale, radians (pi)
  proximity_threshold: 0.5     # link two people when prox >= this, in (0, 1]
  stride_m: 0.4                # person to the o-space centre he or she votes for, metres
  mdl_m2: 0.8                  # cost of one group (or singleton), m^2
  crowding_exponent: 2.0       # gamma of the crowding prior mdl (k_ref / n)^gamma (0 = off)
  crowding_radius_m: 4.0       # n = people within this radius of the group's centre, metres
  crowding_reference_people: 8 # k_ref: the group cost is mdl_m2 at this many people around
  visibility_cost_m2: 0.5      # per member whose view of the centre another person blocks, m^2
  body_radius_m: 0.2           # half-width of such an occluder, metres
  max_heading_offset_rad: 2.356194490192345  # facing further from the centre: no group (3 pi/4)
  max_moves: 1000              # local-search moves per frame
  temporal_bonus_m2: 0.4       # per pair grouped together in the previous frame, m^2 (0 = off)
  heading_smoothing_frames: 5  # circular mean of each track's last n headings (1 = off)
