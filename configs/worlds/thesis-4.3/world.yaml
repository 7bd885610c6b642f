# The thesis' §4.3 "context aware servicing" scenario (Fig. 4-19, Fig. 4-20) on a drawn office
# (draw_map.py). Format: lib/hsm/sim/world.h. Coordinates in metres, map frame, angles radians.
#
#   A  the manager's office (desk, the manager sits facing it)
#   B  the boss's office
#   M  the meeting room (north side of the table: the group's first member)
#   C  the meeting room, south side of the table: where the robot serves snacks to the group
#   K  the kitchen counter (service point: coffee, snack)
#
# Fig. 4-20 in 20-minute blocks between 13:00 and 14:00 on weekdays. The thesis text says the
# boss was "awake and in concentrating mode" around 13:20; the table says relaxed, and we follow
# the table (configs/worlds/README.md).
labels: [concentrating, tired, relaxed, napping, social, neutral]
map: office.yaml
day: {start: "13:00", end: "14:00"}
step_s: 30
psls:
  - {name: A, pose: [3.5, 10.2, 1.5708], sides: [left, right], serve_distance_m: 0.7}
  - {name: B, pose: [10.5, 10.2, 1.5708], sides: [left, right], serve_distance_m: 0.7}
  - {name: M, pose: [5.0, 3.8, -1.5708], sides: [left, right], serve_distance_m: 0.7}
  - {name: C, pose: [7.0, 1.2, 1.5708], sides: [left, right], serve_distance_m: 0.7}
service_points:
  - {name: K, pose: [17.0, 10.5, 1.5708], items: [coffee, snack]}
people:
  - name: manager
    jitter_min: 1
    absent_day_probability: 0.0
    weekly:
      weekdays:
        - {from: "13:00", to: "13:20", psl: A, contexts: {concentrating: 1.0}}
        - {from: "13:20", to: "13:40", psl: A, contexts: {concentrating: 1.0}}
        - {from: "13:40", to: "14:00", psl: A, contexts: {relaxed: 1.0}}
  - name: boss
    jitter_min: 1
    absent_day_probability: 0.0
    weekly:
      weekdays:
        - {from: "13:00", to: "13:20", psl: B, contexts: {napping: 1.0}}
        - {from: "13:20", to: "13:40", psl: B, contexts: {relaxed: 1.0}}
        - {from: "13:40", to: "14:00", psl: B, contexts: {tired: 1.0}}
  # The meeting: two people at the table, neutral then social in the last 20 minutes.
  - name: colleague_m
    jitter_min: 1
    absent_day_probability: 0.0
    weekly:
      weekdays:
        - {from: "13:00", to: "13:20", psl: M, contexts: {neutral: 1.0}}
        - {from: "13:20", to: "13:40", psl: M, contexts: {neutral: 1.0}}
        - {from: "13:40", to: "14:00", psl: M, contexts: {social: 1.0}}
  - name: colleague_c
    jitter_min: 1
    absent_day_probability: 0.0
    weekly:
      weekdays:
        - {from: "13:00", to: "13:20", psl: C, contexts: {neutral: 1.0}}
        - {from: "13:20", to: "13:40", psl: C, contexts: {neutral: 1.0}}
        - {from: "13:40", to: "14:00", psl: C, contexts: {social: 1.0}}
calls:
  # "In the second day ... The manager at A called the robot via a controller (13:00)" to deliver
  # a document to the boss at B.
  - {day: 1, time: "13:00", caller: manager, task: deliver_document, to: boss, priority: normal}
call_rate_per_hour: 0.0
robot:
  start: [10.0, 6.0, 0.0]
  speed_m_s: 0.5
  radius_m: 0.25
  fov_rad: 1.2
  range_m: 6.0
  sensing: {diagonal: 0.8}
