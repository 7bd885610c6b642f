# hsm simulate on offices larger than the robot can watch (configs/worlds/willow, drawn-office).
#
# Mode switch: the thesis switches to active service when the Instant map's mean entropy over
# all places drops below a threshold; in a 24-person office the mean stays near ln K however
# well the robot knows the places it visits, so hsm would stay passive (0.308 of the oracle's
# reward on Willow over 30 days at seed 1, passive 0.303). "local" switches per PSL: the robot serves actively the PSLs whose
# forecast entropy is below the threshold (and calls), and patrols otherwise. 1.7 nats (ln 6 is
# 1.79) keeps out only the PSLs the map knows almost nothing about.
#
# Transition: office contexts last a quarter of an hour to two hours, so a context stays with
# 0.98 per 60 s step (mean stay 50 min) rather than the default 0.9 (10 min), which forgets a
# person's context within minutes of the last look. (0.97 and 0.99 measured worse at seeds 1-2.)
#
# Arrival looks: the robot fuses three detections of the person on arriving at a target before
# it serves (one misdetection in five with sensing diagonal 0.8 is too many for a -10 mistake).
# hsm's ratio to the oracle with 1 / 2 / 3 / 4 looks: 0.751 / 0.814 / 0.833 / 0.831 (seed 1,
# measured before the worlds' robot.sense_interval_s).
#
# Presence history off: with it, hsm runs to desks the weekday history calls occupied but whose
# owner is out (at lunch, in a meeting, away for the day): 111 of the 330 robot-hours of
# Willow's 30 days went on trips to nobody, against 30 for no-history. Seen from the planner, a
# desk's P_hist is right on average but wrong exactly where the robot has not looked lately.
# Without it (today's sightings over the Beta prior's 0.5), hsm's ratio to the oracle on Willow
# (30 days, robot.sense_interval_s 2) is 0.946 / 0.928 / 0.951 / 0.945 at seeds 1-4, against
# 0.912 / 0.921 at seeds 1-2 with it.
#
# Measured (30 days, Willow, bench/simulate_willow.sh), ratio to the oracle's reward: see
# docs/results.md ("Service robot"). With the defaults instead (global forecast entropy 1.2, stay 0.9)
# hsm never leaves passive service and earns what passive does.
simulate:
  mode_entropy: local
  entropy_threshold: 1.7
  arrival_looks: 3
  presence_history: false
mapping:
  transition:
    stay_probability: 0.98
