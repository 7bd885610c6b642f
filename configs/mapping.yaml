# hsm mapping engine: every key with its default (hsm map-replay / eval timeline --config).
# Unknown keys are errors. Equation numbers are the thesis' (reference/thesis.md, ch. 3).
mapping:
  # Label set (thesis §2.1). A timeline replaces it with its own activities or a mapping's.
  labels: [concentrating, tired, relaxed, napping, social, neutral]
  transition:                  # eq. 2.16
    stay_probability: 0.9      # p: a context stays with p, else moves uniformly to the others
    boost: 0.05                # eps_p added to each boosted edge, rows renormalised
    boost_edges: [[concentrating, tired], [tired, relaxed]]
  periodicities:               # one historical map per periodicity q(t) (thesis §3.1)
    - {name: day, period_s: 86400, slot_s: 900, offset_s: 0}
    - {name: week, period_s: 604800, slot_s: 900, offset_s: 0}
    # kind: spectral (hsm's, FreMEn-like; the default kind is slots) finds its own periods among
    # the harmonics period_s / j down to shortest_s (4 weeks ... 6 h: a week, 3.5 days, a day,
    # 12 h and 8 h exactly); a context uses at most max_components of them, their number
    # chosen per place by the predictive likelihood of about the last order_window_s seconds.
    - {name: rhythms, kind: spectral, period_s: 2419200, slot_s: 900, offset_s: 0,
       shortest_s: 21600, max_components: 4, order_window_s: 604800}
  historical:                  # thesis §3.2
    method: dirichlet          # dirichlet (hsm: forgetting counts, mergeable) | bayes (eq. 2.17)
    learning_rate: 1.0         # gamma: weight of a slot visit (dirichlet) / exponent of P(E) (bayes)
    floor: 0.001               # minimum probability of any context in a prior
    forgetting: 0.95           # dirichlet: kept fraction of old counts per slot visit
    prior_count: 0.5           # dirichlet: symmetric pseudo-count per context
    commit: slot               # slot: a visit is learnt when its slot ends | observation: at once
    update_from: posterior     # posterior (the fused estimate) | evidence (evidence terms only)
  fusion:                      # eq. 2.18-2.19
    temporal_weight: 1.0       # theta_phi; 0 drops the temporal term
    default_source_weight: 1.0 # theta of evidence sources not listed in source_weights
    source_weights: {}         # e.g. {S: 1.0, H: 0.5}
    periodic_weights: {}       # theta_kappa per periodicity, e.g. {day: 1.0, week: 0.5}
    periodic_mode: transition  # transition (hsm: prior inside the temporal term) | product (eq. 2.18)
    step_s: 60                 # seconds per transition step
    likelihood_floor: 1.0e-6   # evidence probabilities are clamped to this before the log
  observation:
    nearby_radius_m: 0.5       # R of eq. 2.1: a person's evidence reaches cells within R
    # empty_cell: {neutral: 0.75, ...}   likelihood for visible cells with nobody in them
  logistic: {}                 # eq. 2.5 per scalar evidence source: {H: {w: [..K..], b: [..K..]}}
  # logistic_model: model.json # or model(s) written by hsm fit-logistic (hsm.logistic; a list
  #                            # merges them, e.g. [fit/logistic.json, objects-logistic.json])
  model_choice:                # hsm: candidate models scored online by how well they predict the
                               # evidence (prequential log-likelihood), model-averaged per place
    candidates:                # each: the options above with these changed; [] turns it off
      # periodicity_kind: slots | spectral: the periodicities of that kind (a spectral candidate
      # is left out when there is no spectral periodicity), or periodicities: [day, ...] by name
      - {name: stay x1, periodicity_kind: slots}      # the options as they are, on day and week
      - {name: stay x10, periodicity_kind: slots, transition: {stay_scale: 10}}  # stays x10
      - {name: stay x100, periodicity_kind: slots, transition: {stay_scale: 100}}
      - {name: spectral x1, periodicity_kind: spectral}  # the same three on the spectral map
      - {name: spectral x10, periodicity_kind: spectral, transition: {stay_scale: 10}}
      - {name: spectral x100, periodicity_kind: spectral, transition: {stay_scale: 100}}
      # other keys of a candidate: historical: {method, learning_rate, forgetting,
      # prior_count}, fusion: {periodic_mode, temporal_weight}, transition: {stay_probability}.
      # Candidates with equal periodicity and historical options share their historical maps
      # (bayes maps also need equal stay_probability).
    forgetting: 0.9999         # kept fraction of a candidate's log score per scored observation
    scope: place               # place: weights per place | dataset: one set for all places
    combine: average           # average: Bayesian model average | select: the best so far
