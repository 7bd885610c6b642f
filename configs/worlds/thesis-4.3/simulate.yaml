# `hsm simulate --config` for the §4.3 scenario (world.yaml here), used by tests/e2e/simulate_test.cc.
# A weak Dirichlet prior (0.05 pseudo-counts per context instead of 0.5) so that one day of
# mostly passive mapping already predicts the next day; the mode switch at 1.4 nats keeps day 0
# passive (the forecast fades to the stationary distribution without history) and day 1 active.
# The robot may wait up to 10 minutes at the meeting table for the social block it brought the
# snack for. Measured over seeds 1-20 (3 days): document after the nap in 18, snack from K served
# to the meeting table in the first 4 minutes of the social block in 15.
mapping:
  historical: {prior_count: 0.05}
simulate:
  entropy_threshold: 1.4
  arrival_wait_s: 600
