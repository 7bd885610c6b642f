# hsm scene evidence (hsm extract groups --config): every key with its default. Unknown keys are
# errors. Equation numbers are the thesis' (reference/thesis.md, §2.2, §2.3.3, §2.5).
human_evidence:
  nearby_radius_m: 1.5         # R of eq. 2.1: people and objects within R (and in sight) count
  unknown_blocks: false        # unknown map cells block the line of sight too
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
object_contexts:
  slope: 4.0
  threshold: 0.5
  classes:
    meeting_table: {contexts: [concentrating, tired]}
    desk: {contexts: [concentrating, tired]}
    projector_screen: {contexts: [concentrating, tired], oriented: true}
    cubicle: {contexts: [concentrating, tired]}
    monitor: {contexts: [concentrating, tired], oriented: true}
    laptop: {contexts: [concentrating, tired], oriented: true}
    keyboard: {contexts: [concentrating, tired], oriented: true}
    calculator: {contexts: [concentrating, tired]}
    notebook: {contexts: [concentrating, tired]}
    binder: {contexts: [concentrating, tired]}
    sofa: {contexts: [relaxed, social]}
    fruit: {contexts: [relaxed]}              # apple, banana
    drink: {contexts: [relaxed, social]}      # soda, beer
