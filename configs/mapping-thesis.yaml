# The thesis' mapping method exactly (Chapter 3): Bayes-filter historical maps (eq. 2.17,
# Table 3-1) whose periodic terms multiply the posterior at every timestamp (eq. 2.18).
# configs/mapping.yaml lists every key; the hsm defaults differ in these two, in a spectral map
# that finds its own periods instead of the day and week maps, and in choosing among candidate
# models online (model_choice), which the thesis does not do.
mapping:
  periodicities:
    - {name: day, period_s: 86400, slot_s: 900}
    - {name: week, period_s: 604800, slot_s: 900}
  historical:
    method: bayes
  fusion:
    periodic_mode: product
  model_choice:
    candidates: []
