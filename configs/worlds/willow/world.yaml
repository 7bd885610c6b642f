# A large office on the real Willow Garage map (generated, see configs/worlds/README.md).
# Format: lib/hsm/sim/world.h. The map is outside the repository: $HSM_DATA/maps/willow/
# (HSM_DATA defaults to ../shared/data relative to the working directory).
# 24 people with a desk each (desk_<name>), two meeting rooms with four seats each
# (meeting1_* around (13, 26.5), meeting2_* around (44.3, 27.4)), a lounge with three sofa
# seats (sofa_* around (37, 50.7)) and the kitchen service point K (33.6, 40.3).
# Weekdays: arrive 8:30-9:30, desk work, a 15-minute sofa break in the morning and in the
# afternoon, lunch away 12:00-13:00, a tired dip 13:00-14:30, a weekly one-hour meeting per
# group of four (40 min neutral, then 20 min social), two people nap on a sofa after lunch,
# leave 17:00-18:30. Saturdays: two people come in; Sundays: nobody.
labels: [concentrating, tired, relaxed, napping, social, neutral]
map: $HSM_DATA/maps/willow/willow-full-0.05.yaml
day: {start: "08:00", end: "19:00"}
step_s: 60
psls:
  - {name: desk_alice, pose: [3.40, 44.60, 3.1416], sides: [left, right], serve_distance_m: 0.7}
  - {name: desk_bob, pose: [3.00, 36.90, 4.7124], sides: [left, right], serve_distance_m: 0.7}
  - {name: desk_carol, pose: [3.00, 28.20, 1.5708], sides: [left, right], serve_distance_m: 0.7}
  - {name: desk_dave, pose: [3.00, 24.30, 3.1416], sides: [left, right], serve_distance_m: 0.7}
  - {name: desk_erin, pose: [3.25, 21.70, 1.5708], sides: [left, right], serve_distance_m: 0.7}
  - {name: desk_frank, pose: [4.00, 18.00, 0.0000], sides: [left, right], serve_distance_m: 0.7}
  - {name: desk_grace, pose: [4.15, 13.90, 3.1416], sides: [left, right], serve_distance_m: 0.7}
  - {name: desk_heidi, pose: [7.60, 39.40, 1.5708], sides: [left, right], serve_distance_m: 0.7}
  - {name: desk_ivan, pose: [7.60, 36.40, 0.7854], sides: [left, right], serve_distance_m: 0.7}
  - {name: desk_judy, pose: [7.40, 32.80, 0.0000], sides: [left, right], serve_distance_m: 0.7}
  - {name: desk_karl, pose: [11.10, 18.40, 2.3562], sides: [left, right], serve_distance_m: 0.7}
  - {name: desk_laura, pose: [15.00, 18.40, 3.1416], sides: [left, right], serve_distance_m: 0.7}
  - {name: desk_mallory, pose: [11.30, 14.40, 1.5708], sides: [left, right], serve_distance_m: 0.7}
  - {name: desk_nick, pose: [14.80, 13.30, 4.7124], sides: [left, right], serve_distance_m: 0.7}
  - {name: desk_olivia, pose: [12.10, 10.30, 4.7124], sides: [left, right], serve_distance_m: 0.7}
  - {name: desk_peggy, pose: [15.60, 10.90, 4.7124], sides: [left, right], serve_distance_m: 0.7}
  - {name: desk_quinn, pose: [45.00, 25.40, 4.7124], sides: [left, right], serve_distance_m: 0.7}
  - {name: desk_rupert, pose: [44.80, 14.10, 0.7854], sides: [left, right], serve_distance_m: 0.7}
  - {name: desk_sybil, pose: [44.90, 9.30, 1.5708], sides: [left, right], serve_distance_m: 0.7}
  - {name: desk_trent, pose: [43.00, 46.60, 4.7124], sides: [left, right], serve_distance_m: 0.7}
  - {name: desk_ursula, pose: [42.80, 41.70, 1.5708], sides: [left, right], serve_distance_m: 0.7}
  - {name: desk_victor, pose: [25.60, 51.20, 1.5708], sides: [left, right], serve_distance_m: 0.7}
  - {name: desk_wendy, pose: [34.50, 11.10, 4.7124], sides: [left, right], serve_distance_m: 0.7}
  - {name: desk_xavier, pose: [38.90, 9.30, 1.5708], sides: [left, right], serve_distance_m: 0.7}
  - {name: meeting1_a, pose: [12.00, 26.40, 4.7124], sides: [left, right], serve_distance_m: 0.7}
  - {name: meeting1_b, pose: [13.40, 25.60, 0.0000], sides: [left, right], serve_distance_m: 0.7}
  - {name: meeting1_c, pose: [12.50, 27.90, 3.9270], sides: [left, right], serve_distance_m: 0.7}
  - {name: meeting1_d, pose: [15.70, 26.90, 3.1416], sides: [left, right], serve_distance_m: 0.7}
  - {name: meeting2_a, pose: [43.30, 28.40, 3.1416], sides: [left, right], serve_distance_m: 0.7}
  - {name: meeting2_b, pose: [43.60, 26.10, 1.5708], sides: [left, right], serve_distance_m: 0.7}
  - {name: meeting2_c, pose: [45.20, 28.60, 0.0000], sides: [left, right], serve_distance_m: 0.7}
  - {name: meeting2_d, pose: [45.40, 26.90, 0.0000], sides: [left, right], serve_distance_m: 0.7}
  - {name: sofa_1, pose: [37.35, 50.70, 0.0000], sides: [left, right], serve_distance_m: 0.7}
  - {name: sofa_2, pose: [36.00, 50.00, 0.7854], sides: [left, right], serve_distance_m: 0.7}
  - {name: sofa_3, pose: [38.70, 51.40, 0.0000], sides: [left, right], serve_distance_m: 0.7}
service_points:
  - {name: K, pose: [33.60, 40.30, -1.5708], items: [coffee, snack]}
people:
  - name: alice
    jitter_min: 10
    absent_day_probability: 0.05
    weekly:
      mon:
        - {from: "09:00", to: "10:00", psl: desk_alice, contexts: {concentrating: 0.7, neutral: 0.2, relaxed: 0.1}}
        - {from: "10:00", to: "10:15", psl: sofa_1, contexts: {relaxed: 0.6, social: 0.4}}
        - {from: "10:15", to: "12:00", psl: desk_alice, contexts: {concentrating: 0.7, neutral: 0.2, relaxed: 0.1}}
        - {from: "13:00", to: "14:00", psl: desk_alice, contexts: {tired: 0.6, concentrating: 0.3, neutral: 0.1}}
        - {from: "14:00", to: "14:40", psl: meeting1_a, contexts: {neutral: 0.7, concentrating: 0.3}}
        - {from: "14:40", to: "15:00", psl: meeting1_a, contexts: {social: 0.8, relaxed: 0.2}}
        - {from: "15:00", to: "15:30", psl: desk_alice, contexts: {concentrating: 0.6, neutral: 0.2, tired: 0.2}}
        - {from: "15:30", to: "15:45", psl: sofa_1, contexts: {relaxed: 0.6, social: 0.4}}
        - {from: "15:45", to: "17:15", psl: desk_alice, contexts: {concentrating: 0.6, neutral: 0.2, tired: 0.2}}
      tue:
        - {from: "09:00", to: "10:00", psl: desk_alice, contexts: {concentrating: 0.7, neutral: 0.2, relaxed: 0.1}}
        - {from: "10:00", to: "10:15", psl: sofa_1, contexts: {relaxed: 0.6, social: 0.4}}
        - {from: "10:15", to: "12:00", psl: desk_alice, contexts: {concentrating: 0.7, neutral: 0.2, relaxed: 0.1}}
        - {from: "13:00", to: "14:30", psl: desk_alice, contexts: {tired: 0.6, concentrating: 0.3, neutral: 0.1}}
        - {from: "14:30", to: "15:30", psl: desk_alice, contexts: {concentrating: 0.6, neutral: 0.2, tired: 0.2}}
        - {from: "15:30", to: "15:45", psl: sofa_1, contexts: {relaxed: 0.6, social: 0.4}}
        - {from: "15:45", to: "17:15", psl: desk_alice, contexts: {concentrating: 0.6, neutral: 0.2, tired: 0.2}}
      wed:
        - {from: "09:00", to: "10:00", psl: desk_alice, contexts: {concentrating: 0.7, neutral: 0.2, relaxed: 0.1}}
        - {from: "10:00", to: "10:15", psl: sofa_1, contexts: {relaxed: 0.6, social: 0.4}}
        - {from: "10:15", to: "12:00", psl: desk_alice, contexts: {concentrating: 0.7, neutral: 0.2, relaxed: 0.1}}
        - {from: "13:00", to: "14:30", psl: desk_alice, contexts: {tired: 0.6, concentrating: 0.3, neutral: 0.1}}
        - {from: "14:30", to: "15:30", psl: desk_alice, contexts: {concentrating: 0.6, neutral: 0.2, tired: 0.2}}
        - {from: "15:30", to: "15:45", psl: sofa_1, contexts: {relaxed: 0.6, social: 0.4}}
        - {from: "15:45", to: "17:15", psl: desk_alice, contexts: {concentrating: 0.6, neutral: 0.2, tired: 0.2}}
      thu:
        - {from: "09:00", to: "10:00", psl: desk_alice, contexts: {concentrating: 0.7, neutral: 0.2, relaxed: 0.1}}
        - {from: "10:00", to: "10:15", psl: sofa_1, contexts: {relaxed: 0.6, social: 0.4}}
        - {from: "10:15", to: "12:00", psl: desk_alice, contexts: {concentrating: 0.7, neutral: 0.2, relaxed: 0.1}}
        - {from: "13:00", to: "14:30", psl: desk_alice, contexts: {tired: 0.6, concentrating: 0.3, neutral: 0.1}}
        - {from: "14:30", to: "15:30", psl: desk_alice, contexts: {concentrating: 0.6, neutral: 0.2, tired: 0.2}}
        - {from: "15:30", to: "15:45", psl: sofa_1, contexts: {relaxed: 0.6, social: 0.4}}
        - {from: "15:45", to: "17:15", psl: desk_alice, contexts: {concentrating: 0.6, neutral: 0.2, tired: 0.2}}
      fri:
        - {from: "09:00", to: "10:00", psl: desk_alice, contexts: {concentrating: 0.7, neutral: 0.2, relaxed: 0.1}}
        - {from: "10:00", to: "10:15", psl: sofa_1, contexts: {relaxed: 0.6, social: 0.4}}
        - {from: "10:15", to: "12:00", psl: desk_alice, contexts: {concentrating: 0.7, neutral: 0.2, relaxed: 0.1}}
        - {from: "13:00", to: "14:30", psl: desk_alice, contexts: {tired: 0.6, concentrating: 0.3, neutral: 0.1}}
        - {from: "14:30", to: "15:30", psl: desk_alice, contexts: {concentrating: 0.6, neutral: 0.2, tired: 0.2}}
        - {from: "15:30", to: "15:45", psl: sofa_1, contexts: {relaxed: 0.6, social: 0.4}}
        - {from: "15:45", to: "17:15", psl: desk_alice, contexts: {concentrating: 0.6, neutral: 0.2, tired: 0.2}}
  - name: bob
    jitter_min: 15
    absent_day_probability: 0.05
    weekly:
      mon:
        - {from: "09:15", to: "10:15", psl: desk_bob, contexts: {concentrating: 0.7, neutral: 0.2, relaxed: 0.1}}
        - {from: "10:15", to: "10:30", psl: sofa_2, contexts: {relaxed: 0.6, social: 0.4}}
        - {from: "10:30", to: "12:00", psl: desk_bob, contexts: {concentrating: 0.7, neutral: 0.2, relaxed: 0.1}}
        - {from: "13:00", to: "14:00", psl: desk_bob, contexts: {tired: 0.6, concentrating: 0.3, neutral: 0.1}}
        - {from: "14:00", to: "14:40", psl: meeting1_b, contexts: {neutral: 0.7, concentrating: 0.3}}
        - {from: "14:40", to: "15:00", psl: meeting1_b, contexts: {social: 0.8, relaxed: 0.2}}
        - {from: "15:00", to: "15:40", psl: desk_bob, contexts: {concentrating: 0.6, neutral: 0.2, tired: 0.2}}
        - {from: "15:40", to: "15:55", psl: sofa_2, contexts: {relaxed: 0.6, social: 0.4}}
        - {from: "15:55", to: "18:15", psl: desk_bob, contexts: {concentrating: 0.6, neutral: 0.2, tired: 0.2}}
      tue:
        - {from: "09:15", to: "10:15", psl: desk_bob, contexts: {concentrating: 0.7, neutral: 0.2, relaxed: 0.1}}
        - {from: "10:15", to: "10:30", psl: sofa_2, contexts: {relaxed: 0.6, social: 0.4}}
        - {from: "10:30", to: "12:00", psl: desk_bob, contexts: {concentrating: 0.7, neutral: 0.2, relaxed: 0.1}}
        - {from: "13:00", to: "14:30", psl: desk_bob, contexts: {tired: 0.6, concentrating: 0.3, neutral: 0.1}}
        - {from: "14:30", to: "15:40", psl: desk_bob, contexts: {concentrating: 0.6, neutral: 0.2, tired: 0.2}}
        - {from: "15:40", to: "15:55", psl: sofa_2, contexts: {relaxed: 0.6, social: 0.4}}
        - {from: "15:55", to: "18:15", psl: desk_bob, contexts: {concentrating: 0.6, neutral: 0.2, tired: 0.2}}
      wed:
        - {from: "09:15", to: "10:15", psl: desk_bob, contexts: {concentrating: 0.7, neutral: 0.2, relaxed: 0.1}}
        - {from: "10:15", to: "10:30", psl: sofa_2, contexts: {relaxed: 0.6, social: 0.4}}
        - {from: "10:30", to: "12:00", psl: desk_bob, contexts: {concentrating: 0.7, neutral: 0.2, relaxed: 0.1}}
        - {from: "13:00", to: "14:30", psl: desk_bob, contexts: {tired: 0.6, concentrating: 0.3, neutral: 0.1}}
        - {from: "14:30", to: "15:40", psl: desk_bob, contexts: {concentrating: 0.6, neutral: 0.2, tired: 0.2}}
        - {from: "15:40", to: "15:55", psl: sofa_2, contexts: {relaxed: 0.6, social: 0.4}}
        - {from: "15:55", to: "18:15", psl: desk_bob, contexts: {concentrating: 0.6, neutral: 0.2, tired: 0.2}}
      thu:
        - {from: "09:15", to: "10:15", psl: desk_bob, contexts: {concentrating: 0.7, neutral: 0.2, relaxed: 0.1}}
        - {from: "10:15", to: "10:30", psl: sofa_2, contexts: {relaxed: 0.6, social: 0.4}}
        - {from: "10:30", to: "12:00", psl: desk_bob, contexts: {concentrating: 0.7, neutral: 0.2, relaxed: 0.1}}
        - {from: "13:00", to: "14:30", psl: desk_bob, contexts: {tired: 0.6, concentrating: 0.3, neutral: 0.1}}
        - {from: "14:30", to: "15:40", psl: desk_bob, contexts: {concentrating: 0.6, neutral: 0.2, tired: 0.2}}
        - {from: "15:40", to: "15:55", psl: sofa_2, contexts: {relaxed: 0.6, social: 0.4}}
        - {from: "15:55", to: "18:15", psl: desk_bob, contexts: {concentrating: 0.6, neutral: 0.2, tired: 0.2}}
      fri:
        - {from: "09:15", to: "10:15", psl: desk_bob, contexts: {concentrating: 0.7, neutral: 0.2, relaxed: 0.1}}
        - {from: "10:15", to: "10:30", psl: sofa_2, contexts: {relaxed: 0.6, social: 0.4}}
        - {from: "10:30", to: "12:00", psl: desk_bob, contexts: {concentrating: 0.7, neutral: 0.2, relaxed: 0.1}}
        - {from: "13:00", to: "14:30", psl: desk_bob, contexts: {tired: 0.6, concentrating: 0.3, neutral: 0.1}}
        - {from: "14:30", to: "15:40", psl: desk_bob, contexts: {concentrating: 0.6, neutral: 0.2, tired: 0.2}}
        - {from: "15:40", to: "15:55", psl: sofa_2, contexts: {relaxed: 0.6, social: 0.4}}
        - {from: "15:55", to: "18:15", psl: desk_bob, contexts: {concentrating: 0.6, neutral: 0.2, tired: 0.2}}
  - name: carol
    jitter_min: 10
    absent_day_probability: 0.05
    weekly:
      mon:
        - {from: "08:30", to: "10:30", psl: desk_carol, contexts: {concentrating: 0.7, neutral: 0.2, relaxed: 0.1}}
        - {from: "10:30", to: "10:45", psl: sofa_3, contexts: {relaxed: 0.6, social: 0.4}}
        - {from: "10:45", to: "12:00", psl: desk_carol, contexts: {concentrating: 0.7, neutral: 0.2, relaxed: 0.1}}
        - {from: "13:00", to: "14:00", psl: desk_carol, contexts: {tired: 0.6, concentrating: 0.3, neutral: 0.1}}
        - {from: "14:00", to: "14:40", psl: meeting1_c, contexts: {neutral: 0.7, concentrating: 0.3}}
        - {from: "14:40", to: "15:00", psl: meeting1_c, contexts: {social: 0.8, relaxed: 0.2}}
        - {from: "15:00", to: "15:50", psl: desk_carol, contexts: {concentrating: 0.6, neutral: 0.2, tired: 0.2}}
        - {from: "15:50", to: "16:05", psl: sofa_3, contexts: {relaxed: 0.6, social: 0.4}}
        - {from: "16:05", to: "17:00", psl: desk_carol, contexts: {concentrating: 0.6, neutral: 0.2, tired: 0.2}}
      tue:
        - {from: "08:30", to: "10:30", psl: desk_carol, contexts: {concentrating: 0.7, neutral: 0.2, relaxed: 0.1}}
        - {from: "10:30", to: "10:45", psl: sofa_3, contexts: {relaxed: 0.6, social: 0.4}}
        - {from: "10:45", to: "12:00", psl: desk_carol, contexts: {concentrating: 0.7, neutral: 0.2, relaxed: 0.1}}
        - {from: "13:00", to: "14:30", psl: desk_carol, contexts: {tired: 0.6, concentrating: 0.3, neutral: 0.1}}
        - {from: "14:30", to: "15:50", psl: desk_carol, contexts: {concentrating: 0.6, neutral: 0.2, tired: 0.2}}
        - {from: "15:50", to: "16:05", psl: sofa_3, contexts: {relaxed: 0.6, social: 0.4}}
        - {from: "16:05", to: "17:00", psl: desk_carol, contexts: {concentrating: 0.6, neutral: 0.2, tired: 0.2}}
      wed:
        - {from: "08:30", to: "10:30", psl: desk_carol, contexts: {concentrating: 0.7, neutral: 0.2, relaxed: 0.1}}
        - {from: "10:30", to: "10:45", psl: sofa_3, contexts: {relaxed: 0.6, social: 0.4}}
        - {from: "10:45", to: "12:00", psl: desk_carol, contexts: {concentrating: 0.7, neutral: 0.2, relaxed: 0.1}}
        - {from: "13:00", to: "14:30", psl: desk_carol, contexts: {tired: 0.6, concentrating: 0.3, neutral: 0.1}}
        - {from: "14:30", to: "15:50", psl: desk_carol, contexts: {concentrating: 0.6, neutral: 0.2, tired: 0.2}}
        - {from: "15:50", to: "16:05", psl: sofa_3, contexts: {relaxed: 0.6, social: 0.4}}
        - {from: "16:05", to: "17:00", psl: desk_carol, contexts: {concentrating: 0.6, neutral: 0.2, tired: 0.2}}
      thu:
        - {from: "08:30", to: "10:30", psl: desk_carol, contexts: {concentrating: 0.7, neutral: 0.2, relaxed: 0.1}}
        - {from: "10:30", to: "10:45", psl: sofa_3, contexts: {relaxed: 0.6, social: 0.4}}
        - {from: "10:45", to: "12:00", psl: desk_carol, contexts: {concentrating: 0.7, neutral: 0.2, relaxed: 0.1}}
        - {from: "13:00", to: "14:30", psl: desk_carol, contexts: {tired: 0.6, concentrating: 0.3, neutral: 0.1}}
        - {from: "14:30", to: "15:50", psl: desk_carol, contexts: {concentrating: 0.6, neutral: 0.2, tired: 0.2}}
        - {from: "15:50", to: "16:05", psl: sofa_3, contexts: {relaxed: 0.6, social: 0.4}}
        - {from: "16:05", to: "17:00", psl: desk_carol, contexts: {concentrating: 0.6, neutral: 0.2, tired: 0.2}}
      fri:
        - {from: "08:30", to: "10:30", psl: desk_carol, contexts: {concentrating: 0.7, neutral: 0.2, relaxed: 0.1}}
        - {from: "10:30", to: "10:45", psl: sofa_3, contexts: {relaxed: 0.6, social: 0.4}}
        - {from: "10:45", to: "12:00", psl: desk_carol, contexts: {concentrating: 0.7, neutral: 0.2, relaxed: 0.1}}
        - {from: "13:00", to: "14:30", psl: desk_carol, contexts: {tired: 0.6, concentrating: 0.3, neutral: 0.1}}
        - {from: "14:30", to: "15:50", psl: desk_carol, contexts: {concentrating: 0.6, neutral: 0.2, tired: 0.2}}
        - {from: "15:50", to: "16:05", psl: sofa_3, contexts: {relaxed: 0.6, social: 0.4}}
        - {from: "16:05", to: "17:00", psl: desk_carol, contexts: {concentrating: 0.6, neutral: 0.2, tired: 0.2}}
  - name: dave
    jitter_min: 15
    absent_day_probability: 0.05
    weekly:
      mon:
        - {from: "09:30", to: "10:45", psl: desk_dave, contexts: {concentrating: 0.7, neutral: 0.2, relaxed: 0.1}}
        - {from: "10:45", to: "11:00", psl: sofa_1, contexts: {relaxed: 0.6, social: 0.4}}
        - {from: "11:00", to: "12:00", psl: desk_dave, contexts: {concentrating: 0.7, neutral: 0.2, relaxed: 0.1}}
        - {from: "13:00", to: "14:00", psl: desk_dave, contexts: {tired: 0.6, concentrating: 0.3, neutral: 0.1}}
        - {from: "14:00", to: "14:40", psl: meeting1_d, contexts: {neutral: 0.7, concentrating: 0.3}}
        - {from: "14:40", to: "15:00", psl: meeting1_d, contexts: {social: 0.8, relaxed: 0.2}}
        - {from: "15:00", to: "16:00", psl: desk_dave, contexts: {concentrating: 0.6, neutral: 0.2, tired: 0.2}}
        - {from: "16:00", to: "16:15", psl: sofa_1, contexts: {relaxed: 0.6, social: 0.4}}
        - {from: "16:15", to: "17:00", psl: desk_dave, contexts: {concentrating: 0.6, neutral: 0.2, tired: 0.2}}
      tue:
        - {from: "09:30", to: "10:45", psl: desk_dave, contexts: {concentrating: 0.7, neutral: 0.2, relaxed: 0.1}}
        - {from: "10:45", to: "11:00", psl: sofa_1, contexts: {relaxed: 0.6, social: 0.4}}
        - {from: "11:00", to: "12:00", psl: desk_dave, contexts: {concentrating: 0.7, neutral: 0.2, relaxed: 0.1}}
        - {from: "13:00", to: "14:30", psl: desk_dave, contexts: {tired: 0.6, concentrating: 0.3, neutral: 0.1}}
        - {from: "14:30", to: "16:00", psl: desk_dave, contexts: {concentrating: 0.6, neutral: 0.2, tired: 0.2}}
        - {from: "16:00", to: "16:15", psl: sofa_1, contexts: {relaxed: 0.6, social: 0.4}}
        - {from: "16:15", to: "17:00", psl: desk_dave, contexts: {concentrating: 0.6, neutral: 0.2, tired: 0.2}}
      wed:
        - {from: "09:30", to: "10:45", psl: desk_dave, contexts: {concentrating: 0.7, neutral: 0.2, relaxed: 0.1}}
        - {from: "10:45", to: "11:00", psl: sofa_1, contexts: {relaxed: 0.6, social: 0.4}}
        - {from: "11:00", to: "12:00", psl: desk_dave, contexts: {concentrating: 0.7, neutral: 0.2, relaxed: 0.1}}
        - {from: "13:00", to: "14:30", psl: desk_dave, contexts: {tired: 0.6, concentrating: 0.3, neutral: 0.1}}
        - {from: "14:30", to: "16:00", psl: desk_dave, contexts: {concentrating: 0.6, neutral: 0.2, tired: 0.2}}
        - {from: "16:00", to: "16:15", psl: sofa_1, contexts: {relaxed: 0.6, social: 0.4}}
        - {from: "16:15", to: "17:00", psl: desk_dave, contexts: {concentrating: 0.6, neutral: 0.2, tired: 0.2}}
      thu:
        - {from: "09:30", to: "10:45", psl: desk_dave, contexts: {concentrating: 0.7, neutral: 0.2, relaxed: 0.1}}
        - {from: "10:45", to: "11:00", psl: sofa_1, contexts: {relaxed: 0.6, social: 0.4}}
        - {from: "11:00", to: "12:00", psl: desk_dave, contexts: {concentrating: 0.7, neutral: 0.2, relaxed: 0.1}}
        - {from: "13:00", to: "14:30", psl: desk_dave, contexts: {tired: 0.6, concentrating: 0.3, neutral: 0.1}}
        - {from: "14:30", to: "16:00", psl: desk_dave, contexts: {concentrating: 0.6, neutral: 0.2, tired: 0.2}}
        - {from: "16:00", to: "16:15", psl: sofa_1, contexts: {relaxed: 0.6, social: 0.4}}
        - {from: "16:15", to: "17:00", psl: desk_dave, contexts: {concentrating: 0.6, neutral: 0.2, tired: 0.2}}
      fri:
        - {from: "09:30", to: "10:45", psl: desk_dave, contexts: {concentrating: 0.7, neutral: 0.2, relaxed: 0.1}}
        - {from: "10:45", to: "11:00", psl: sofa_1, contexts: {relaxed: 0.6, social: 0.4}}
        - {from: "11:00", to: "12:00", psl: desk_dave, contexts: {concentrating: 0.7, neutral: 0.2, relaxed: 0.1}}
        - {from: "13:00", to: "14:30", psl: desk_dave, contexts: {tired: 0.6, concentrating: 0.3, neutral: 0.1}}
        - {from: "14:30", to: "16:00", psl: desk_dave, contexts: {concentrating: 0.6, neutral: 0.2, tired: 0.2}}
        - {from: "16:00", to: "16:15", psl: sofa_1, contexts: {relaxed: 0.6, social: 0.4}}
        - {from: "16:15", to: "17:00", psl: desk_dave, contexts: {concentrating: 0.6, neutral: 0.2, tired: 0.2}}
      sat:
        - {from: "10:00", to: "14:00", psl: desk_dave, contexts: {concentrating: 0.8, neutral: 0.2}}
  - name: erin
    jitter_min: 10
    absent_day_probability: 0.05
    weekly:
      mon:
        - {from: "09:00", to: "11:00", psl: desk_erin, contexts: {concentrating: 0.7, neutral: 0.2, relaxed: 0.1}}
        - {from: "11:00", to: "11:15", psl: sofa_2, contexts: {relaxed: 0.6, social: 0.4}}
        - {from: "11:15", to: "12:00", psl: desk_erin, contexts: {concentrating: 0.7, neutral: 0.2, relaxed: 0.1}}
        - {from: "13:00", to: "14:00", psl: desk_erin, contexts: {tired: 0.6, concentrating: 0.3, neutral: 0.1}}
        - {from: "14:00", to: "14:40", psl: meeting2_a, contexts: {neutral: 0.7, concentrating: 0.3}}
        - {from: "14:40", to: "15:00", psl: meeting2_a, contexts: {social: 0.8, relaxed: 0.2}}
        - {from: "15:00", to: "15:30", psl: desk_erin, contexts: {concentrating: 0.6, neutral: 0.2, tired: 0.2}}
        - {from: "15:30", to: "15:45", psl: sofa_2, contexts: {relaxed: 0.6, social: 0.4}}
        - {from: "15:45", to: "18:00", psl: desk_erin, contexts: {concentrating: 0.6, neutral: 0.2, tired: 0.2}}
      tue:
        - {from: "09:00", to: "11:00", psl: desk_erin, contexts: {concentrating: 0.7, neutral: 0.2, relaxed: 0.1}}
        - {from: "11:00", to: "11:15", psl: sofa_2, contexts: {relaxed: 0.6, social: 0.4}}
        - {from: "11:15", to: "12:00", psl: desk_erin, contexts: {concentrating: 0.7, neutral: 0.2, relaxed: 0.1}}
        - {from: "13:00", to: "14:30", psl: desk_erin, contexts: {tired: 0.6, concentrating: 0.3, neutral: 0.1}}
        - {from: "14:30", to: "15:30", psl: desk_erin, contexts: {concentrating: 0.6, neutral: 0.2, tired: 0.2}}
        - {from: "15:30", to: "15:45", psl: sofa_2, contexts: {relaxed: 0.6, social: 0.4}}
        - {from: "15:45", to: "18:00", psl: desk_erin, contexts: {concentrating: 0.6, neutral: 0.2, tired: 0.2}}
      wed:
        - {from: "09:00", to: "11:00", psl: desk_erin, contexts: {concentrating: 0.7, neutral: 0.2, relaxed: 0.1}}
        - {from: "11:00", to: "11:15", psl: sofa_2, contexts: {relaxed: 0.6, social: 0.4}}
        - {from: "11:15", to: "12:00", psl: desk_erin, contexts: {concentrating: 0.7, neutral: 0.2, relaxed: 0.1}}
        - {from: "13:00", to: "14:30", psl: desk_erin, contexts: {tired: 0.6, concentrating: 0.3, neutral: 0.1}}
        - {from: "14:30", to: "15:30", psl: desk_erin, contexts: {concentrating: 0.6, neutral: 0.2, tired: 0.2}}
        - {from: "15:30", to: "15:45", psl: sofa_2, contexts: {relaxed: 0.6, social: 0.4}}
        - {from: "15:45", to: "18:00", psl: desk_erin, contexts: {concentrating: 0.6, neutral: 0.2, tired: 0.2}}
      thu:
        - {from: "09:00", to: "11:00", psl: desk_erin, contexts: {concentrating: 0.7, neutral: 0.2, relaxed: 0.1}}
        - {from: "11:00", to: "11:15", psl: sofa_2, contexts: {relaxed: 0.6, social: 0.4}}
        - {from: "11:15", to: "12:00", psl: desk_erin, contexts: {concentrating: 0.7, neutral: 0.2, relaxed: 0.1}}
        - {from: "13:00", to: "14:30", psl: desk_erin, contexts: {tired: 0.6, concentrating: 0.3, neutral: 0.1}}
        - {from: "14:30", to: "15:30", psl: desk_erin, contexts: {concentrating: 0.6, neutral: 0.2, tired: 0.2}}
        - {from: "15:30", to: "15:45", psl: sofa_2, contexts: {relaxed: 0.6, social: 0.4}}
        - {from: "15:45", to: "18:00", psl: desk_erin, contexts: {concentrating: 0.6, neutral: 0.2, tired: 0.2}}
      fri:
        - {from: "09:00", to: "11:00", psl: desk_erin, contexts: {concentrating: 0.7, neutral: 0.2, relaxed: 0.1}}
        - {from: "11:00", to: "11:15", psl: sofa_2, contexts: {relaxed: 0.6, social: 0.4}}
        - {from: "11:15", to: "12:00", psl: desk_erin, contexts: {concentrating: 0.7, neutral: 0.2, relaxed: 0.1}}
        - {from: "13:00", to: "14:30", psl: desk_erin, contexts: {tired: 0.6, concentrating: 0.3, neutral: 0.1}}
        - {from: "14:30", to: "15:30", psl: desk_erin, contexts: {concentrating: 0.6, neutral: 0.2, tired: 0.2}}
        - {from: "15:30", to: "15:45", psl: sofa_2, contexts: {relaxed: 0.6, social: 0.4}}
        - {from: "15:45", to: "18:00", psl: desk_erin, contexts: {concentrating: 0.6, neutral: 0.2, tired: 0.2}}
  - name: frank
    jitter_min: 15
    absent_day_probability: 0.05
    weekly:
      mon:
        - {from: "08:30", to: "10:00", psl: desk_frank, contexts: {concentrating: 0.7, neutral: 0.2, relaxed: 0.1}}
        - {from: "10:00", to: "10:15", psl: sofa_3, contexts: {relaxed: 0.6, social: 0.4}}
        - {from: "10:15", to: "12:00", psl: desk_frank, contexts: {concentrating: 0.7, neutral: 0.2, relaxed: 0.1}}
        - {from: "13:00", to: "13:30", psl: sofa_1, contexts: {napping: 0.8, tired: 0.2}}
        - {from: "13:30", to: "14:00", psl: desk_frank, contexts: {tired: 0.6, concentrating: 0.3, neutral: 0.1}}
        - {from: "14:00", to: "14:40", psl: meeting2_b, contexts: {neutral: 0.7, concentrating: 0.3}}
        - {from: "14:40", to: "15:00", psl: meeting2_b, contexts: {social: 0.8, relaxed: 0.2}}
        - {from: "15:00", to: "15:40", psl: desk_frank, contexts: {concentrating: 0.6, neutral: 0.2, tired: 0.2}}
        - {from: "15:40", to: "15:55", psl: sofa_3, contexts: {relaxed: 0.6, social: 0.4}}
        - {from: "15:55", to: "18:00", psl: desk_frank, contexts: {concentrating: 0.6, neutral: 0.2, tired: 0.2}}
      tue:
        - {from: "08:30", to: "10:00", psl: desk_frank, contexts: {concentrating: 0.7, neutral: 0.2, relaxed: 0.1}}
        - {from: "10:00", to: "10:15", psl: sofa_3, contexts: {relaxed: 0.6, social: 0.4}}
        - {from: "10:15", to: "12:00", psl: desk_frank, contexts: {concentrating: 0.7, neutral: 0.2, relaxed: 0.1}}
        - {from: "13:00", to: "13:30", psl: sofa_1, contexts: {napping: 0.8, tired: 0.2}}
        - {from: "13:30", to: "14:30", psl: desk_frank, contexts: {tired: 0.6, concentrating: 0.3, neutral: 0.1}}
        - {from: "14:30", to: "15:40", psl: desk_frank, contexts: {concentrating: 0.6, neutral: 0.2, tired: 0.2}}
        - {from: "15:40", to: "15:55", psl: sofa_3, contexts: {relaxed: 0.6, social: 0.4}}
        - {from: "15:55", to: "18:00", psl: desk_frank, contexts: {concentrating: 0.6, neutral: 0.2, tired: 0.2}}
      wed:
        - {from: "08:30", to: "10:00", psl: desk_frank, contexts: {concentrating: 0.7, neutral: 0.2, relaxed: 0.1}}
        - {from: "10:00", to: "10:15", psl: sofa_3, contexts: {relaxed: 0.6, social: 0.4}}
        - {from: "10:15", to: "12:00", psl: desk_frank, contexts: {concentrating: 0.7, neutral: 0.2, relaxed: 0.1}}
        - {from: "13:00", to: "13:30", psl: sofa_1, contexts: {napping: 0.8, tired: 0.2}}
        - {from: "13:30", to: "14:30", psl: desk_frank, contexts: {tired: 0.6, concentrating: 0.3, neutral: 0.1}}
        - {from: "14:30", to: "15:40", psl: desk_frank, contexts: {concentrating: 0.6, neutral: 0.2, tired: 0.2}}
        - {from: "15:40", to: "15:55", psl: sofa_3, contexts: {relaxed: 0.6, social: 0.4}}
        - {from: "15:55", to: "18:00", psl: desk_frank, contexts: {concentrating: 0.6, neutral: 0.2, tired: 0.2}}
      thu:
        - {from: "08:30", to: "10:00", psl: desk_frank, contexts: {concentrating: 0.7, neutral: 0.2, relaxed: 0.1}}
        - {from: "10:00", to: "10:15", psl: sofa_3, contexts: {relaxed: 0.6, social: 0.4}}
        - {from: "10:15", to: "12:00", psl: desk_frank, contexts: {concentrating: 0.7, neutral: 0.2, relaxed: 0.1}}
        - {from: "13:00", to: "13:30", psl: sofa_1, contexts: {napping: 0.8, tired: 0.2}}
        - {from: "13:30", to: "14:30", psl: desk_frank, contexts: {tired: 0.6, concentrating: 0.3, neutral: 0.1}}
        - {from: "14:30", to: "15:40", psl: desk_frank, contexts: {concentrating: 0.6, neutral: 0.2, tired: 0.2}}
        - {from: "15:40", to: "15:55", psl: sofa_3, contexts: {relaxed: 0.6, social: 0.4}}
        - {from: "15:55", to: "18:00", psl: desk_frank, contexts: {concentrating: 0.6, neutral: 0.2, tired: 0.2}}
      fri:
        - {from: "08:30", to: "10:00", psl: desk_frank, contexts: {concentrating: 0.7, neutral: 0.2, relaxed: 0.1}}
        - {from: "10:00", to: "10:15", psl: sofa_3, contexts: {relaxed: 0.6, social: 0.4}}
        - {from: "10:15", to: "12:00", psl: desk_frank, contexts: {concentrating: 0.7, neutral: 0.2, relaxed: 0.1}}
        - {from: "13:00", to: "13:30", psl: sofa_1, contexts: {napping: 0.8, tired: 0.2}}
        - {from: "13:30", to: "14:30", psl: desk_frank, contexts: {tired: 0.6, concentrating: 0.3, neutral: 0.1}}
        - {from: "14:30", to: "15:40", psl: desk_frank, contexts: {concentrating: 0.6, neutral: 0.2, tired: 0.2}}
        - {from: "15:40", to: "15:55", psl: sofa_3, contexts: {relaxed: 0.6, social: 0.4}}
        - {from: "15:55", to: "18:00", psl: desk_frank, contexts: {concentrating: 0.6, neutral: 0.2, tired: 0.2}}
  - name: grace
    jitter_min: 10
    absent_day_probability: 0.05
    weekly:
      mon:
        - {from: "08:45", to: "10:15", psl: desk_grace, contexts: {concentrating: 0.7, neutral: 0.2, relaxed: 0.1}}
        - {from: "10:15", to: "10:30", psl: sofa_1, contexts: {relaxed: 0.6, social: 0.4}}
        - {from: "10:30", to: "12:00", psl: desk_grace, contexts: {concentrating: 0.7, neutral: 0.2, relaxed: 0.1}}
        - {from: "13:00", to: "14:00", psl: desk_grace, contexts: {tired: 0.6, concentrating: 0.3, neutral: 0.1}}
        - {from: "14:00", to: "14:40", psl: meeting2_c, contexts: {neutral: 0.7, concentrating: 0.3}}
        - {from: "14:40", to: "15:00", psl: meeting2_c, contexts: {social: 0.8, relaxed: 0.2}}
        - {from: "15:00", to: "15:50", psl: desk_grace, contexts: {concentrating: 0.6, neutral: 0.2, tired: 0.2}}
        - {from: "15:50", to: "16:05", psl: sofa_1, contexts: {relaxed: 0.6, social: 0.4}}
        - {from: "16:05", to: "17:00", psl: desk_grace, contexts: {concentrating: 0.6, neutral: 0.2, tired: 0.2}}
      tue:
        - {from: "08:45", to: "10:15", psl: desk_grace, contexts: {concentrating: 0.7, neutral: 0.2, relaxed: 0.1}}
        - {from: "10:15", to: "10:30", psl: sofa_1, contexts: {relaxed: 0.6, social: 0.4}}
        - {from: "10:30", to: "12:00", psl: desk_grace, contexts: {concentrating: 0.7, neutral: 0.2, relaxed: 0.1}}
        - {from: "13:00", to: "14:30", psl: desk_grace, contexts: {tired: 0.6, concentrating: 0.3, neutral: 0.1}}
        - {from: "14:30", to: "15:50", psl: desk_grace, contexts: {concentrating: 0.6, neutral: 0.2, tired: 0.2}}
        - {from: "15:50", to: "16:05", psl: sofa_1, contexts: {relaxed: 0.6, social: 0.4}}
        - {from: "16:05", to: "17:00", psl: desk_grace, contexts: {concentrating: 0.6, neutral: 0.2, tired: 0.2}}
      wed:
        - {from: "08:45", to: "10:15", psl: desk_grace, contexts: {concentrating: 0.7, neutral: 0.2, relaxed: 0.1}}
        - {from: "10:15", to: "10:30", psl: sofa_1, contexts: {relaxed: 0.6, social: 0.4}}
        - {from: "10:30", to: "12:00", psl: desk_grace, contexts: {concentrating: 0.7, neutral: 0.2, relaxed: 0.1}}
        - {from: "13:00", to: "14:30", psl: desk_grace, contexts: {tired: 0.6, concentrating: 0.3, neutral: 0.1}}
        - {from: "14:30", to: "15:50", psl: desk_grace, contexts: {concentrating: 0.6, neutral: 0.2, tired: 0.2}}
        - {from: "15:50", to: "16:05", psl: sofa_1, contexts: {relaxed: 0.6, social: 0.4}}
        - {from: "16:05", to: "17:00", psl: desk_grace, contexts: {concentrating: 0.6, neutral: 0.2, tired: 0.2}}
      thu:
        - {from: "08:45", to: "10:15", psl: desk_grace, contexts: {concentrating: 0.7, neutral: 0.2, relaxed: 0.1}}
        - {from: "10:15", to: "10:30", psl: sofa_1, contexts: {relaxed: 0.6, social: 0.4}}
        - {from: "10:30", to: "12:00", psl: desk_grace, contexts: {concentrating: 0.7, neutral: 0.2, relaxed: 0.1}}
        - {from: "13:00", to: "14:30", psl: desk_grace, contexts: {tired: 0.6, concentrating: 0.3, neutral: 0.1}}
        - {from: "14:30", to: "15:50", psl: desk_grace, contexts: {concentrating: 0.6, neutral: 0.2, tired: 0.2}}
        - {from: "15:50", to: "16:05", psl: sofa_1, contexts: {relaxed: 0.6, social: 0.4}}
        - {from: "16:05", to: "17:00", psl: desk_grace, contexts: {concentrating: 0.6, neutral: 0.2, tired: 0.2}}
      fri:
        - {from: "08:45", to: "10:15", psl: desk_grace, contexts: {concentrating: 0.7, neutral: 0.2, relaxed: 0.1}}
        - {from: "10:15", to: "10:30", psl: sofa_1, contexts: {relaxed: 0.6, social: 0.4}}
        - {from: "10:30", to: "12:00", psl: desk_grace, contexts: {concentrating: 0.7, neutral: 0.2, relaxed: 0.1}}
        - {from: "13:00", to: "14:30", psl: desk_grace, contexts: {tired: 0.6, concentrating: 0.3, neutral: 0.1}}
        - {from: "14:30", to: "15:50", psl: desk_grace, contexts: {concentrating: 0.6, neutral: 0.2, tired: 0.2}}
        - {from: "15:50", to: "16:05", psl: sofa_1, contexts: {relaxed: 0.6, social: 0.4}}
        - {from: "16:05", to: "17:00", psl: desk_grace, contexts: {concentrating: 0.6, neutral: 0.2, tired: 0.2}}
  - name: heidi
    jitter_min: 15
    absent_day_probability: 0.05
    weekly:
      mon:
        - {from: "08:30", to: "10:30", psl: desk_heidi, contexts: {concentrating: 0.7, neutral: 0.2, relaxed: 0.1}}
        - {from: "10:30", to: "10:45", psl: sofa_2, contexts: {relaxed: 0.6, social: 0.4}}
        - {from: "10:45", to: "12:00", psl: desk_heidi, contexts: {concentrating: 0.7, neutral: 0.2, relaxed: 0.1}}
        - {from: "13:00", to: "14:00", psl: desk_heidi, contexts: {tired: 0.6, concentrating: 0.3, neutral: 0.1}}
        - {from: "14:00", to: "14:40", psl: meeting2_d, contexts: {neutral: 0.7, concentrating: 0.3}}
        - {from: "14:40", to: "15:00", psl: meeting2_d, contexts: {social: 0.8, relaxed: 0.2}}
        - {from: "15:00", to: "16:00", psl: desk_heidi, contexts: {concentrating: 0.6, neutral: 0.2, tired: 0.2}}
        - {from: "16:00", to: "16:15", psl: sofa_2, contexts: {relaxed: 0.6, social: 0.4}}
        - {from: "16:15", to: "17:45", psl: desk_heidi, contexts: {concentrating: 0.6, neutral: 0.2, tired: 0.2}}
      tue:
        - {from: "08:30", to: "10:30", psl: desk_heidi, contexts: {concentrating: 0.7, neutral: 0.2, relaxed: 0.1}}
        - {from: "10:30", to: "10:45", psl: sofa_2, contexts: {relaxed: 0.6, social: 0.4}}
        - {from: "10:45", to: "12:00", psl: desk_heidi, contexts: {concentrating: 0.7, neutral: 0.2, relaxed: 0.1}}
        - {from: "13:00", to: "14:30", psl: desk_heidi, contexts: {tired: 0.6, concentrating: 0.3, neutral: 0.1}}
        - {from: "14:30", to: "16:00", psl: desk_heidi, contexts: {concentrating: 0.6, neutral: 0.2, tired: 0.2}}
        - {from: "16:00", to: "16:15", psl: sofa_2, contexts: {relaxed: 0.6, social: 0.4}}
        - {from: "16:15", to: "17:45", psl: desk_heidi, contexts: {concentrating: 0.6, neutral: 0.2, tired: 0.2}}
      wed:
        - {from: "08:30", to: "10:30", psl: desk_heidi, contexts: {concentrating: 0.7, neutral: 0.2, relaxed: 0.1}}
        - {from: "10:30", to: "10:45", psl: sofa_2, contexts: {relaxed: 0.6, social: 0.4}}
        - {from: "10:45", to: "12:00", psl: desk_heidi, contexts: {concentrating: 0.7, neutral: 0.2, relaxed: 0.1}}
        - {from: "13:00", to: "14:30", psl: desk_heidi, contexts: {tired: 0.6, concentrating: 0.3, neutral: 0.1}}
        - {from: "14:30", to: "16:00", psl: desk_heidi, contexts: {concentrating: 0.6, neutral: 0.2, tired: 0.2}}
        - {from: "16:00", to: "16:15", psl: sofa_2, contexts: {relaxed: 0.6, social: 0.4}}
        - {from: "16:15", to: "17:45", psl: desk_heidi, contexts: {concentrating: 0.6, neutral: 0.2, tired: 0.2}}
      thu:
        - {from: "08:30", to: "10:30", psl: desk_heidi, contexts: {concentrating: 0.7, neutral: 0.2, relaxed: 0.1}}
        - {from: "10:30", to: "10:45", psl: sofa_2, contexts: {relaxed: 0.6, social: 0.4}}
        - {from: "10:45", to: "12:00", psl: desk_heidi, contexts: {concentrating: 0.7, neutral: 0.2, relaxed: 0.1}}
        - {from: "13:00", to: "14:30", psl: desk_heidi, contexts: {tired: 0.6, concentrating: 0.3, neutral: 0.1}}
        - {from: "14:30", to: "16:00", psl: desk_heidi, contexts: {concentrating: 0.6, neutral: 0.2, tired: 0.2}}
        - {from: "16:00", to: "16:15", psl: sofa_2, contexts: {relaxed: 0.6, social: 0.4}}
        - {from: "16:15", to: "17:45", psl: desk_heidi, contexts: {concentrating: 0.6, neutral: 0.2, tired: 0.2}}
      fri:
        - {from: "08:30", to: "10:30", psl: desk_heidi, contexts: {concentrating: 0.7, neutral: 0.2, relaxed: 0.1}}
        - {from: "10:30", to: "10:45", psl: sofa_2, contexts: {relaxed: 0.6, social: 0.4}}
        - {from: "10:45", to: "12:00", psl: desk_heidi, contexts: {concentrating: 0.7, neutral: 0.2, relaxed: 0.1}}
        - {from: "13:00", to: "14:30", psl: desk_heidi, contexts: {tired: 0.6, concentrating: 0.3, neutral: 0.1}}
        - {from: "14:30", to: "16:00", psl: desk_heidi, contexts: {concentrating: 0.6, neutral: 0.2, tired: 0.2}}
        - {from: "16:00", to: "16:15", psl: sofa_2, contexts: {relaxed: 0.6, social: 0.4}}
        - {from: "16:15", to: "17:45", psl: desk_heidi, contexts: {concentrating: 0.6, neutral: 0.2, tired: 0.2}}
  - name: ivan
    jitter_min: 10
    absent_day_probability: 0.05
    weekly:
      mon:
        - {from: "09:15", to: "10:45", psl: desk_ivan, contexts: {concentrating: 0.7, neutral: 0.2, relaxed: 0.1}}
        - {from: "10:45", to: "11:00", psl: sofa_3, contexts: {relaxed: 0.6, social: 0.4}}
        - {from: "11:00", to: "12:00", psl: desk_ivan, contexts: {concentrating: 0.7, neutral: 0.2, relaxed: 0.1}}
        - {from: "13:00", to: "14:30", psl: desk_ivan, contexts: {tired: 0.6, concentrating: 0.3, neutral: 0.1}}
        - {from: "14:30", to: "15:30", psl: desk_ivan, contexts: {concentrating: 0.6, neutral: 0.2, tired: 0.2}}
        - {from: "15:30", to: "15:45", psl: sofa_3, contexts: {relaxed: 0.6, social: 0.4}}
        - {from: "15:45", to: "17:00", psl: desk_ivan, contexts: {concentrating: 0.6, neutral: 0.2, tired: 0.2}}
      tue:
        - {from: "09:15", to: "10:00", psl: desk_ivan, contexts: {concentrating: 0.7, neutral: 0.2, relaxed: 0.1}}
        - {from: "10:00", to: "10:40", psl: meeting1_a, contexts: {neutral: 0.7, concentrating: 0.3}}
        - {from: "10:40", to: "11:00", psl: meeting1_a, contexts: {social: 0.8, relaxed: 0.2}}
        - {from: "11:00", to: "12:00", psl: desk_ivan, contexts: {concentrating: 0.7, neutral: 0.2, relaxed: 0.1}}
        - {from: "13:00", to: "14:30", psl: desk_ivan, contexts: {tired: 0.6, concentrating: 0.3, neutral: 0.1}}
        - {from: "14:30", to: "15:30", psl: desk_ivan, contexts: {concentrating: 0.6, neutral: 0.2, tired: 0.2}}
        - {from: "15:30", to: "15:45", psl: sofa_3, contexts: {relaxed: 0.6, social: 0.4}}
        - {from: "15:45", to: "17:00", psl: desk_ivan, contexts: {concentrating: 0.6, neutral: 0.2, tired: 0.2}}
      wed:
        - {from: "09:15", to: "10:45", psl: desk_ivan, contexts: {concentrating: 0.7, neutral: 0.2, relaxed: 0.1}}
        - {from: "10:45", to: "11:00", psl: sofa_3, contexts: {relaxed: 0.6, social: 0.4}}
        - {from: "11:00", to: "12:00", psl: desk_ivan, contexts: {concentrating: 0.7, neutral: 0.2, relaxed: 0.1}}
        - {from: "13:00", to: "14:30", psl: desk_ivan, contexts: {tired: 0.6, concentrating: 0.3, neutral: 0.1}}
        - {from: "14:30", to: "15:30", psl: desk_ivan, contexts: {concentrating: 0.6, neutral: 0.2, tired: 0.2}}
        - {from: "15:30", to: "15:45", psl: sofa_3, contexts: {relaxed: 0.6, social: 0.4}}
        - {from: "15:45", to: "17:00", psl: desk_ivan, contexts: {concentrating: 0.6, neutral: 0.2, tired: 0.2}}
      thu:
        - {from: "09:15", to: "10:45", psl: desk_ivan, contexts: {concentrating: 0.7, neutral: 0.2, relaxed: 0.1}}
        - {from: "10:45", to: "11:00", psl: sofa_3, contexts: {relaxed: 0.6, social: 0.4}}
        - {from: "11:00", to: "12:00", psl: desk_ivan, contexts: {concentrating: 0.7, neutral: 0.2, relaxed: 0.1}}
        - {from: "13:00", to: "14:30", psl: desk_ivan, contexts: {tired: 0.6, concentrating: 0.3, neutral: 0.1}}
        - {from: "14:30", to: "15:30", psl: desk_ivan, contexts: {concentrating: 0.6, neutral: 0.2, tired: 0.2}}
        - {from: "15:30", to: "15:45", psl: sofa_3, contexts: {relaxed: 0.6, social: 0.4}}
        - {from: "15:45", to: "17:00", psl: desk_ivan, contexts: {concentrating: 0.6, neutral: 0.2, tired: 0.2}}
      fri:
        - {from: "09:15", to: "10:45", psl: desk_ivan, contexts: {concentrating: 0.7, neutral: 0.2, relaxed: 0.1}}
        - {from: "10:45", to: "11:00", psl: sofa_3, contexts: {relaxed: 0.6, social: 0.4}}
        - {from: "11:00", to: "12:00", psl: desk_ivan, contexts: {concentrating: 0.7, neutral: 0.2, relaxed: 0.1}}
        - {from: "13:00", to: "14:30", psl: desk_ivan, contexts: {tired: 0.6, concentrating: 0.3, neutral: 0.1}}
        - {from: "14:30", to: "15:30", psl: desk_ivan, contexts: {concentrating: 0.6, neutral: 0.2, tired: 0.2}}
        - {from: "15:30", to: "15:45", psl: sofa_3, contexts: {relaxed: 0.6, social: 0.4}}
        - {from: "15:45", to: "17:00", psl: desk_ivan, contexts: {concentrating: 0.6, neutral: 0.2, tired: 0.2}}
  - name: judy
    jitter_min: 15
    absent_day_probability: 0.05
    weekly:
      mon:
        - {from: "08:45", to: "11:00", psl: desk_judy, contexts: {concentrating: 0.7, neutral: 0.2, relaxed: 0.1}}
        - {from: "11:00", to: "11:15", psl: sofa_1, contexts: {relaxed: 0.6, social: 0.4}}
        - {from: "11:15", to: "12:00", psl: desk_judy, contexts: {concentrating: 0.7, neutral: 0.2, relaxed: 0.1}}
        - {from: "13:00", to: "14:30", psl: desk_judy, contexts: {tired: 0.6, concentrating: 0.3, neutral: 0.1}}
        - {from: "14:30", to: "15:40", psl: desk_judy, contexts: {concentrating: 0.6, neutral: 0.2, tired: 0.2}}
        - {from: "15:40", to: "15:55", psl: sofa_1, contexts: {relaxed: 0.6, social: 0.4}}
        - {from: "15:55", to: "17:00", psl: desk_judy, contexts: {concentrating: 0.6, neutral: 0.2, tired: 0.2}}
      tue:
        - {from: "08:45", to: "10:00", psl: desk_judy, contexts: {concentrating: 0.7, neutral: 0.2, relaxed: 0.1}}
        - {from: "10:00", to: "10:40", psl: meeting1_b, contexts: {neutral: 0.7, concentrating: 0.3}}
        - {from: "10:40", to: "11:00", psl: meeting1_b, contexts: {social: 0.8, relaxed: 0.2}}
        - {from: "11:00", to: "11:15", psl: sofa_1, contexts: {relaxed: 0.6, social: 0.4}}
        - {from: "11:15", to: "12:00", psl: desk_judy, contexts: {concentrating: 0.7, neutral: 0.2, relaxed: 0.1}}
        - {from: "13:00", to: "14:30", psl: desk_judy, contexts: {tired: 0.6, concentrating: 0.3, neutral: 0.1}}
        - {from: "14:30", to: "15:40", psl: desk_judy, contexts: {concentrating: 0.6, neutral: 0.2, tired: 0.2}}
        - {from: "15:40", to: "15:55", psl: sofa_1, contexts: {relaxed: 0.6, social: 0.4}}
        - {from: "15:55", to: "17:00", psl: desk_judy, contexts: {concentrating: 0.6, neutral: 0.2, tired: 0.2}}
      wed:
        - {from: "08:45", to: "11:00", psl: desk_judy, contexts: {concentrating: 0.7, neutral: 0.2, relaxed: 0.1}}
        - {from: "11:00", to: "11:15", psl: sofa_1, contexts: {relaxed: 0.6, social: 0.4}}
        - {from: "11:15", to: "12:00", psl: desk_judy, contexts: {concentrating: 0.7, neutral: 0.2, relaxed: 0.1}}
        - {from: "13:00", to: "14:30", psl: desk_judy, contexts: {tired: 0.6, concentrating: 0.3, neutral: 0.1}}
        - {from: "14:30", to: "15:40", psl: desk_judy, contexts: {concentrating: 0.6, neutral: 0.2, tired: 0.2}}
        - {from: "15:40", to: "15:55", psl: sofa_1, contexts: {relaxed: 0.6, social: 0.4}}
        - {from: "15:55", to: "17:00", psl: desk_judy, contexts: {concentrating: 0.6, neutral: 0.2, tired: 0.2}}
      thu:
        - {from: "08:45", to: "11:00", psl: desk_judy, contexts: {concentrating: 0.7, neutral: 0.2, relaxed: 0.1}}
        - {from: "11:00", to: "11:15", psl: sofa_1, contexts: {relaxed: 0.6, social: 0.4}}
        - {from: "11:15", to: "12:00", psl: desk_judy, contexts: {concentrating: 0.7, neutral: 0.2, relaxed: 0.1}}
        - {from: "13:00", to: "14:30", psl: desk_judy, contexts: {tired: 0.6, concentrating: 0.3, neutral: 0.1}}
        - {from: "14:30", to: "15:40", psl: desk_judy, contexts: {concentrating: 0.6, neutral: 0.2, tired: 0.2}}
        - {from: "15:40", to: "15:55", psl: sofa_1, contexts: {relaxed: 0.6, social: 0.4}}
        - {from: "15:55", to: "17:00", psl: desk_judy, contexts: {concentrating: 0.6, neutral: 0.2, tired: 0.2}}
      fri:
        - {from: "08:45", to: "11:00", psl: desk_judy, contexts: {concentrating: 0.7, neutral: 0.2, relaxed: 0.1}}
        - {from: "11:00", to: "11:15", psl: sofa_1, contexts: {relaxed: 0.6, social: 0.4}}
        - {from: "11:15", to: "12:00", psl: desk_judy, contexts: {concentrating: 0.7, neutral: 0.2, relaxed: 0.1}}
        - {from: "13:00", to: "14:30", psl: desk_judy, contexts: {tired: 0.6, concentrating: 0.3, neutral: 0.1}}
        - {from: "14:30", to: "15:40", psl: desk_judy, contexts: {concentrating: 0.6, neutral: 0.2, tired: 0.2}}
        - {from: "15:40", to: "15:55", psl: sofa_1, contexts: {relaxed: 0.6, social: 0.4}}
        - {from: "15:55", to: "17:00", psl: desk_judy, contexts: {concentrating: 0.6, neutral: 0.2, tired: 0.2}}
  - name: karl
    jitter_min: 10
    absent_day_probability: 0.05
    weekly:
      mon:
        - {from: "09:30", to: "10:00", psl: desk_karl, contexts: {concentrating: 0.7, neutral: 0.2, relaxed: 0.1}}
        - {from: "10:00", to: "10:15", psl: sofa_2, contexts: {relaxed: 0.6, social: 0.4}}
        - {from: "10:15", to: "12:00", psl: desk_karl, contexts: {concentrating: 0.7, neutral: 0.2, relaxed: 0.1}}
        - {from: "13:00", to: "14:30", psl: desk_karl, contexts: {tired: 0.6, concentrating: 0.3, neutral: 0.1}}
        - {from: "14:30", to: "15:50", psl: desk_karl, contexts: {concentrating: 0.6, neutral: 0.2, tired: 0.2}}
        - {from: "15:50", to: "16:05", psl: sofa_2, contexts: {relaxed: 0.6, social: 0.4}}
        - {from: "16:05", to: "17:45", psl: desk_karl, contexts: {concentrating: 0.6, neutral: 0.2, tired: 0.2}}
      tue:
        - {from: "09:30", to: "10:00", psl: desk_karl, contexts: {concentrating: 0.7, neutral: 0.2, relaxed: 0.1}}
        - {from: "10:00", to: "10:40", psl: meeting1_c, contexts: {neutral: 0.7, concentrating: 0.3}}
        - {from: "10:40", to: "11:00", psl: meeting1_c, contexts: {social: 0.8, relaxed: 0.2}}
        - {from: "11:00", to: "12:00", psl: desk_karl, contexts: {concentrating: 0.7, neutral: 0.2, relaxed: 0.1}}
        - {from: "13:00", to: "14:30", psl: desk_karl, contexts: {tired: 0.6, concentrating: 0.3, neutral: 0.1}}
        - {from: "14:30", to: "15:50", psl: desk_karl, contexts: {concentrating: 0.6, neutral: 0.2, tired: 0.2}}
        - {from: "15:50", to: "16:05", psl: sofa_2, contexts: {relaxed: 0.6, social: 0.4}}
        - {from: "16:05", to: "17:45", psl: desk_karl, contexts: {concentrating: 0.6, neutral: 0.2, tired: 0.2}}
      wed:
        - {from: "09:30", to: "10:00", psl: desk_karl, contexts: {concentrating: 0.7, neutral: 0.2, relaxed: 0.1}}
        - {from: "10:00", to: "10:15", psl: sofa_2, contexts: {relaxed: 0.6, social: 0.4}}
        - {from: "10:15", to: "12:00", psl: desk_karl, contexts: {concentrating: 0.7, neutral: 0.2, relaxed: 0.1}}
        - {from: "13:00", to: "14:30", psl: desk_karl, contexts: {tired: 0.6, concentrating: 0.3, neutral: 0.1}}
        - {from: "14:30", to: "15:50", psl: desk_karl, contexts: {concentrating: 0.6, neutral: 0.2, tired: 0.2}}
        - {from: "15:50", to: "16:05", psl: sofa_2, contexts: {relaxed: 0.6, social: 0.4}}
        - {from: "16:05", to: "17:45", psl: desk_karl, contexts: {concentrating: 0.6, neutral: 0.2, tired: 0.2}}
      thu:
        - {from: "09:30", to: "10:00", psl: desk_karl, contexts: {concentrating: 0.7, neutral: 0.2, relaxed: 0.1}}
        - {from: "10:00", to: "10:15", psl: sofa_2, contexts: {relaxed: 0.6, social: 0.4}}
        - {from: "10:15", to: "12:00", psl: desk_karl, contexts: {concentrating: 0.7, neutral: 0.2, relaxed: 0.1}}
        - {from: "13:00", to: "14:30", psl: desk_karl, contexts: {tired: 0.6, concentrating: 0.3, neutral: 0.1}}
        - {from: "14:30", to: "15:50", psl: desk_karl, contexts: {concentrating: 0.6, neutral: 0.2, tired: 0.2}}
        - {from: "15:50", to: "16:05", psl: sofa_2, contexts: {relaxed: 0.6, social: 0.4}}
        - {from: "16:05", to: "17:45", psl: desk_karl, contexts: {concentrating: 0.6, neutral: 0.2, tired: 0.2}}
      fri:
        - {from: "09:30", to: "10:00", psl: desk_karl, contexts: {concentrating: 0.7, neutral: 0.2, relaxed: 0.1}}
        - {from: "10:00", to: "10:15", psl: sofa_2, contexts: {relaxed: 0.6, social: 0.4}}
        - {from: "10:15", to: "12:00", psl: desk_karl, contexts: {concentrating: 0.7, neutral: 0.2, relaxed: 0.1}}
        - {from: "13:00", to: "14:30", psl: desk_karl, contexts: {tired: 0.6, concentrating: 0.3, neutral: 0.1}}
        - {from: "14:30", to: "15:50", psl: desk_karl, contexts: {concentrating: 0.6, neutral: 0.2, tired: 0.2}}
        - {from: "15:50", to: "16:05", psl: sofa_2, contexts: {relaxed: 0.6, social: 0.4}}
        - {from: "16:05", to: "17:45", psl: desk_karl, contexts: {concentrating: 0.6, neutral: 0.2, tired: 0.2}}
  - name: laura
    jitter_min: 15
    absent_day_probability: 0.05
    weekly:
      mon:
        - {from: "08:30", to: "10:15", psl: desk_laura, contexts: {concentrating: 0.7, neutral: 0.2, relaxed: 0.1}}
        - {from: "10:15", to: "10:30", psl: sofa_3, contexts: {relaxed: 0.6, social: 0.4}}
        - {from: "10:30", to: "12:00", psl: desk_laura, contexts: {concentrating: 0.7, neutral: 0.2, relaxed: 0.1}}
        - {from: "13:00", to: "14:30", psl: desk_laura, contexts: {tired: 0.6, concentrating: 0.3, neutral: 0.1}}
        - {from: "14:30", to: "16:00", psl: desk_laura, contexts: {concentrating: 0.6, neutral: 0.2, tired: 0.2}}
        - {from: "16:00", to: "16:15", psl: sofa_3, contexts: {relaxed: 0.6, social: 0.4}}
        - {from: "16:15", to: "18:30", psl: desk_laura, contexts: {concentrating: 0.6, neutral: 0.2, tired: 0.2}}
      tue:
        - {from: "08:30", to: "10:00", psl: desk_laura, contexts: {concentrating: 0.7, neutral: 0.2, relaxed: 0.1}}
        - {from: "10:00", to: "10:40", psl: meeting1_d, contexts: {neutral: 0.7, concentrating: 0.3}}
        - {from: "10:40", to: "11:00", psl: meeting1_d, contexts: {social: 0.8, relaxed: 0.2}}
        - {from: "11:00", to: "12:00", psl: desk_laura, contexts: {concentrating: 0.7, neutral: 0.2, relaxed: 0.1}}
        - {from: "13:00", to: "14:30", psl: desk_laura, contexts: {tired: 0.6, concentrating: 0.3, neutral: 0.1}}
        - {from: "14:30", to: "16:00", psl: desk_laura, contexts: {concentrating: 0.6, neutral: 0.2, tired: 0.2}}
        - {from: "16:00", to: "16:15", psl: sofa_3, contexts: {relaxed: 0.6, social: 0.4}}
        - {from: "16:15", to: "18:30", psl: desk_laura, contexts: {concentrating: 0.6, neutral: 0.2, tired: 0.2}}
      wed:
        - {from: "08:30", to: "10:15", psl: desk_laura, contexts: {concentrating: 0.7, neutral: 0.2, relaxed: 0.1}}
        - {from: "10:15", to: "10:30", psl: sofa_3, contexts: {relaxed: 0.6, social: 0.4}}
        - {from: "10:30", to: "12:00", psl: desk_laura, contexts: {concentrating: 0.7, neutral: 0.2, relaxed: 0.1}}
        - {from: "13:00", to: "14:30", psl: desk_laura, contexts: {tired: 0.6, concentrating: 0.3, neutral: 0.1}}
        - {from: "14:30", to: "16:00", psl: desk_laura, contexts: {concentrating: 0.6, neutral: 0.2, tired: 0.2}}
        - {from: "16:00", to: "16:15", psl: sofa_3, contexts: {relaxed: 0.6, social: 0.4}}
        - {from: "16:15", to: "18:30", psl: desk_laura, contexts: {concentrating: 0.6, neutral: 0.2, tired: 0.2}}
      thu:
        - {from: "08:30", to: "10:15", psl: desk_laura, contexts: {concentrating: 0.7, neutral: 0.2, relaxed: 0.1}}
        - {from: "10:15", to: "10:30", psl: sofa_3, contexts: {relaxed: 0.6, social: 0.4}}
        - {from: "10:30", to: "12:00", psl: desk_laura, contexts: {concentrating: 0.7, neutral: 0.2, relaxed: 0.1}}
        - {from: "13:00", to: "14:30", psl: desk_laura, contexts: {tired: 0.6, concentrating: 0.3, neutral: 0.1}}
        - {from: "14:30", to: "16:00", psl: desk_laura, contexts: {concentrating: 0.6, neutral: 0.2, tired: 0.2}}
        - {from: "16:00", to: "16:15", psl: sofa_3, contexts: {relaxed: 0.6, social: 0.4}}
        - {from: "16:15", to: "18:30", psl: desk_laura, contexts: {concentrating: 0.6, neutral: 0.2, tired: 0.2}}
      fri:
        - {from: "08:30", to: "10:15", psl: desk_laura, contexts: {concentrating: 0.7, neutral: 0.2, relaxed: 0.1}}
        - {from: "10:15", to: "10:30", psl: sofa_3, contexts: {relaxed: 0.6, social: 0.4}}
        - {from: "10:30", to: "12:00", psl: desk_laura, contexts: {concentrating: 0.7, neutral: 0.2, relaxed: 0.1}}
        - {from: "13:00", to: "14:30", psl: desk_laura, contexts: {tired: 0.6, concentrating: 0.3, neutral: 0.1}}
        - {from: "14:30", to: "16:00", psl: desk_laura, contexts: {concentrating: 0.6, neutral: 0.2, tired: 0.2}}
        - {from: "16:00", to: "16:15", psl: sofa_3, contexts: {relaxed: 0.6, social: 0.4}}
        - {from: "16:15", to: "18:30", psl: desk_laura, contexts: {concentrating: 0.6, neutral: 0.2, tired: 0.2}}
      sat:
        - {from: "11:00", to: "15:00", psl: desk_laura, contexts: {concentrating: 0.8, neutral: 0.2}}
  - name: mallory
    jitter_min: 10
    absent_day_probability: 0.05
    weekly:
      mon:
        - {from: "09:30", to: "10:30", psl: desk_mallory, contexts: {concentrating: 0.7, neutral: 0.2, relaxed: 0.1}}
        - {from: "10:30", to: "10:45", psl: sofa_1, contexts: {relaxed: 0.6, social: 0.4}}
        - {from: "10:45", to: "12:00", psl: desk_mallory, contexts: {concentrating: 0.7, neutral: 0.2, relaxed: 0.1}}
        - {from: "13:00", to: "14:30", psl: desk_mallory, contexts: {tired: 0.6, concentrating: 0.3, neutral: 0.1}}
        - {from: "14:30", to: "15:30", psl: desk_mallory, contexts: {concentrating: 0.6, neutral: 0.2, tired: 0.2}}
        - {from: "15:30", to: "15:45", psl: sofa_1, contexts: {relaxed: 0.6, social: 0.4}}
        - {from: "15:45", to: "17:00", psl: desk_mallory, contexts: {concentrating: 0.6, neutral: 0.2, tired: 0.2}}
      tue:
        - {from: "09:30", to: "10:30", psl: desk_mallory, contexts: {concentrating: 0.7, neutral: 0.2, relaxed: 0.1}}
        - {from: "10:30", to: "10:45", psl: sofa_1, contexts: {relaxed: 0.6, social: 0.4}}
        - {from: "10:45", to: "12:00", psl: desk_mallory, contexts: {concentrating: 0.7, neutral: 0.2, relaxed: 0.1}}
        - {from: "13:00", to: "14:30", psl: desk_mallory, contexts: {tired: 0.6, concentrating: 0.3, neutral: 0.1}}
        - {from: "14:30", to: "15:30", psl: desk_mallory, contexts: {concentrating: 0.6, neutral: 0.2, tired: 0.2}}
        - {from: "15:30", to: "15:45", psl: sofa_1, contexts: {relaxed: 0.6, social: 0.4}}
        - {from: "15:45", to: "17:00", psl: desk_mallory, contexts: {concentrating: 0.6, neutral: 0.2, tired: 0.2}}
      wed:
        - {from: "09:30", to: "10:30", psl: desk_mallory, contexts: {concentrating: 0.7, neutral: 0.2, relaxed: 0.1}}
        - {from: "10:30", to: "10:45", psl: sofa_1, contexts: {relaxed: 0.6, social: 0.4}}
        - {from: "10:45", to: "12:00", psl: desk_mallory, contexts: {concentrating: 0.7, neutral: 0.2, relaxed: 0.1}}
        - {from: "13:00", to: "14:30", psl: desk_mallory, contexts: {tired: 0.6, concentrating: 0.3, neutral: 0.1}}
        - {from: "14:30", to: "15:00", psl: desk_mallory, contexts: {concentrating: 0.6, neutral: 0.2, tired: 0.2}}
        - {from: "15:00", to: "15:40", psl: meeting2_a, contexts: {neutral: 0.7, concentrating: 0.3}}
        - {from: "15:40", to: "16:00", psl: meeting2_a, contexts: {social: 0.8, relaxed: 0.2}}
        - {from: "16:00", to: "17:00", psl: desk_mallory, contexts: {concentrating: 0.6, neutral: 0.2, tired: 0.2}}
      thu:
        - {from: "09:30", to: "10:30", psl: desk_mallory, contexts: {concentrating: 0.7, neutral: 0.2, relaxed: 0.1}}
        - {from: "10:30", to: "10:45", psl: sofa_1, contexts: {relaxed: 0.6, social: 0.4}}
        - {from: "10:45", to: "12:00", psl: desk_mallory, contexts: {concentrating: 0.7, neutral: 0.2, relaxed: 0.1}}
        - {from: "13:00", to: "14:30", psl: desk_mallory, contexts: {tired: 0.6, concentrating: 0.3, neutral: 0.1}}
        - {from: "14:30", to: "15:30", psl: desk_mallory, contexts: {concentrating: 0.6, neutral: 0.2, tired: 0.2}}
        - {from: "15:30", to: "15:45", psl: sofa_1, contexts: {relaxed: 0.6, social: 0.4}}
        - {from: "15:45", to: "17:00", psl: desk_mallory, contexts: {concentrating: 0.6, neutral: 0.2, tired: 0.2}}
      fri:
        - {from: "09:30", to: "10:30", psl: desk_mallory, contexts: {concentrating: 0.7, neutral: 0.2, relaxed: 0.1}}
        - {from: "10:30", to: "10:45", psl: sofa_1, contexts: {relaxed: 0.6, social: 0.4}}
        - {from: "10:45", to: "12:00", psl: desk_mallory, contexts: {concentrating: 0.7, neutral: 0.2, relaxed: 0.1}}
        - {from: "13:00", to: "14:30", psl: desk_mallory, contexts: {tired: 0.6, concentrating: 0.3, neutral: 0.1}}
        - {from: "14:30", to: "15:30", psl: desk_mallory, contexts: {concentrating: 0.6, neutral: 0.2, tired: 0.2}}
        - {from: "15:30", to: "15:45", psl: sofa_1, contexts: {relaxed: 0.6, social: 0.4}}
        - {from: "15:45", to: "17:00", psl: desk_mallory, contexts: {concentrating: 0.6, neutral: 0.2, tired: 0.2}}
  - name: nick
    jitter_min: 15
    absent_day_probability: 0.05
    weekly:
      mon:
        - {from: "08:45", to: "10:45", psl: desk_nick, contexts: {concentrating: 0.7, neutral: 0.2, relaxed: 0.1}}
        - {from: "10:45", to: "11:00", psl: sofa_2, contexts: {relaxed: 0.6, social: 0.4}}
        - {from: "11:00", to: "12:00", psl: desk_nick, contexts: {concentrating: 0.7, neutral: 0.2, relaxed: 0.1}}
        - {from: "13:00", to: "14:30", psl: desk_nick, contexts: {tired: 0.6, concentrating: 0.3, neutral: 0.1}}
        - {from: "14:30", to: "15:40", psl: desk_nick, contexts: {concentrating: 0.6, neutral: 0.2, tired: 0.2}}
        - {from: "15:40", to: "15:55", psl: sofa_2, contexts: {relaxed: 0.6, social: 0.4}}
        - {from: "15:55", to: "18:15", psl: desk_nick, contexts: {concentrating: 0.6, neutral: 0.2, tired: 0.2}}
      tue:
        - {from: "08:45", to: "10:45", psl: desk_nick, contexts: {concentrating: 0.7, neutral: 0.2, relaxed: 0.1}}
        - {from: "10:45", to: "11:00", psl: sofa_2, contexts: {relaxed: 0.6, social: 0.4}}
        - {from: "11:00", to: "12:00", psl: desk_nick, contexts: {concentrating: 0.7, neutral: 0.2, relaxed: 0.1}}
        - {from: "13:00", to: "14:30", psl: desk_nick, contexts: {tired: 0.6, concentrating: 0.3, neutral: 0.1}}
        - {from: "14:30", to: "15:40", psl: desk_nick, contexts: {concentrating: 0.6, neutral: 0.2, tired: 0.2}}
        - {from: "15:40", to: "15:55", psl: sofa_2, contexts: {relaxed: 0.6, social: 0.4}}
        - {from: "15:55", to: "18:15", psl: desk_nick, contexts: {concentrating: 0.6, neutral: 0.2, tired: 0.2}}
      wed:
        - {from: "08:45", to: "10:45", psl: desk_nick, contexts: {concentrating: 0.7, neutral: 0.2, relaxed: 0.1}}
        - {from: "10:45", to: "11:00", psl: sofa_2, contexts: {relaxed: 0.6, social: 0.4}}
        - {from: "11:00", to: "12:00", psl: desk_nick, contexts: {concentrating: 0.7, neutral: 0.2, relaxed: 0.1}}
        - {from: "13:00", to: "14:30", psl: desk_nick, contexts: {tired: 0.6, concentrating: 0.3, neutral: 0.1}}
        - {from: "14:30", to: "15:00", psl: desk_nick, contexts: {concentrating: 0.6, neutral: 0.2, tired: 0.2}}
        - {from: "15:00", to: "15:40", psl: meeting2_b, contexts: {neutral: 0.7, concentrating: 0.3}}
        - {from: "15:40", to: "16:00", psl: meeting2_b, contexts: {social: 0.8, relaxed: 0.2}}
        - {from: "16:00", to: "18:15", psl: desk_nick, contexts: {concentrating: 0.6, neutral: 0.2, tired: 0.2}}
      thu:
        - {from: "08:45", to: "10:45", psl: desk_nick, contexts: {concentrating: 0.7, neutral: 0.2, relaxed: 0.1}}
        - {from: "10:45", to: "11:00", psl: sofa_2, contexts: {relaxed: 0.6, social: 0.4}}
        - {from: "11:00", to: "12:00", psl: desk_nick, contexts: {concentrating: 0.7, neutral: 0.2, relaxed: 0.1}}
        - {from: "13:00", to: "14:30", psl: desk_nick, contexts: {tired: 0.6, concentrating: 0.3, neutral: 0.1}}
        - {from: "14:30", to: "15:40", psl: desk_nick, contexts: {concentrating: 0.6, neutral: 0.2, tired: 0.2}}
        - {from: "15:40", to: "15:55", psl: sofa_2, contexts: {relaxed: 0.6, social: 0.4}}
        - {from: "15:55", to: "18:15", psl: desk_nick, contexts: {concentrating: 0.6, neutral: 0.2, tired: 0.2}}
      fri:
        - {from: "08:45", to: "10:45", psl: desk_nick, contexts: {concentrating: 0.7, neutral: 0.2, relaxed: 0.1}}
        - {from: "10:45", to: "11:00", psl: sofa_2, contexts: {relaxed: 0.6, social: 0.4}}
        - {from: "11:00", to: "12:00", psl: desk_nick, contexts: {concentrating: 0.7, neutral: 0.2, relaxed: 0.1}}
        - {from: "13:00", to: "14:30", psl: desk_nick, contexts: {tired: 0.6, concentrating: 0.3, neutral: 0.1}}
        - {from: "14:30", to: "15:40", psl: desk_nick, contexts: {concentrating: 0.6, neutral: 0.2, tired: 0.2}}
        - {from: "15:40", to: "15:55", psl: sofa_2, contexts: {relaxed: 0.6, social: 0.4}}
        - {from: "15:55", to: "18:15", psl: desk_nick, contexts: {concentrating: 0.6, neutral: 0.2, tired: 0.2}}
  - name: olivia
    jitter_min: 10
    absent_day_probability: 0.05
    weekly:
      mon:
        - {from: "09:30", to: "11:00", psl: desk_olivia, contexts: {concentrating: 0.7, neutral: 0.2, relaxed: 0.1}}
        - {from: "11:00", to: "11:15", psl: sofa_3, contexts: {relaxed: 0.6, social: 0.4}}
        - {from: "11:15", to: "12:00", psl: desk_olivia, contexts: {concentrating: 0.7, neutral: 0.2, relaxed: 0.1}}
        - {from: "13:00", to: "14:30", psl: desk_olivia, contexts: {tired: 0.6, concentrating: 0.3, neutral: 0.1}}
        - {from: "14:30", to: "15:50", psl: desk_olivia, contexts: {concentrating: 0.6, neutral: 0.2, tired: 0.2}}
        - {from: "15:50", to: "16:05", psl: sofa_3, contexts: {relaxed: 0.6, social: 0.4}}
        - {from: "16:05", to: "17:00", psl: desk_olivia, contexts: {concentrating: 0.6, neutral: 0.2, tired: 0.2}}
      tue:
        - {from: "09:30", to: "11:00", psl: desk_olivia, contexts: {concentrating: 0.7, neutral: 0.2, relaxed: 0.1}}
        - {from: "11:00", to: "11:15", psl: sofa_3, contexts: {relaxed: 0.6, social: 0.4}}
        - {from: "11:15", to: "12:00", psl: desk_olivia, contexts: {concentrating: 0.7, neutral: 0.2, relaxed: 0.1}}
        - {from: "13:00", to: "14:30", psl: desk_olivia, contexts: {tired: 0.6, concentrating: 0.3, neutral: 0.1}}
        - {from: "14:30", to: "15:50", psl: desk_olivia, contexts: {concentrating: 0.6, neutral: 0.2, tired: 0.2}}
        - {from: "15:50", to: "16:05", psl: sofa_3, contexts: {relaxed: 0.6, social: 0.4}}
        - {from: "16:05", to: "17:00", psl: desk_olivia, contexts: {concentrating: 0.6, neutral: 0.2, tired: 0.2}}
      wed:
        - {from: "09:30", to: "11:00", psl: desk_olivia, contexts: {concentrating: 0.7, neutral: 0.2, relaxed: 0.1}}
        - {from: "11:00", to: "11:15", psl: sofa_3, contexts: {relaxed: 0.6, social: 0.4}}
        - {from: "11:15", to: "12:00", psl: desk_olivia, contexts: {concentrating: 0.7, neutral: 0.2, relaxed: 0.1}}
        - {from: "13:00", to: "14:30", psl: desk_olivia, contexts: {tired: 0.6, concentrating: 0.3, neutral: 0.1}}
        - {from: "14:30", to: "15:00", psl: desk_olivia, contexts: {concentrating: 0.6, neutral: 0.2, tired: 0.2}}
        - {from: "15:00", to: "15:40", psl: meeting2_c, contexts: {neutral: 0.7, concentrating: 0.3}}
        - {from: "15:40", to: "16:00", psl: meeting2_c, contexts: {social: 0.8, relaxed: 0.2}}
        - {from: "16:00", to: "16:05", psl: sofa_3, contexts: {relaxed: 0.6, social: 0.4}}
        - {from: "16:05", to: "17:00", psl: desk_olivia, contexts: {concentrating: 0.6, neutral: 0.2, tired: 0.2}}
      thu:
        - {from: "09:30", to: "11:00", psl: desk_olivia, contexts: {concentrating: 0.7, neutral: 0.2, relaxed: 0.1}}
        - {from: "11:00", to: "11:15", psl: sofa_3, contexts: {relaxed: 0.6, social: 0.4}}
        - {from: "11:15", to: "12:00", psl: desk_olivia, contexts: {concentrating: 0.7, neutral: 0.2, relaxed: 0.1}}
        - {from: "13:00", to: "14:30", psl: desk_olivia, contexts: {tired: 0.6, concentrating: 0.3, neutral: 0.1}}
        - {from: "14:30", to: "15:50", psl: desk_olivia, contexts: {concentrating: 0.6, neutral: 0.2, tired: 0.2}}
        - {from: "15:50", to: "16:05", psl: sofa_3, contexts: {relaxed: 0.6, social: 0.4}}
        - {from: "16:05", to: "17:00", psl: desk_olivia, contexts: {concentrating: 0.6, neutral: 0.2, tired: 0.2}}
      fri:
        - {from: "09:30", to: "11:00", psl: desk_olivia, contexts: {concentrating: 0.7, neutral: 0.2, relaxed: 0.1}}
        - {from: "11:00", to: "11:15", psl: sofa_3, contexts: {relaxed: 0.6, social: 0.4}}
        - {from: "11:15", to: "12:00", psl: desk_olivia, contexts: {concentrating: 0.7, neutral: 0.2, relaxed: 0.1}}
        - {from: "13:00", to: "14:30", psl: desk_olivia, contexts: {tired: 0.6, concentrating: 0.3, neutral: 0.1}}
        - {from: "14:30", to: "15:50", psl: desk_olivia, contexts: {concentrating: 0.6, neutral: 0.2, tired: 0.2}}
        - {from: "15:50", to: "16:05", psl: sofa_3, contexts: {relaxed: 0.6, social: 0.4}}
        - {from: "16:05", to: "17:00", psl: desk_olivia, contexts: {concentrating: 0.6, neutral: 0.2, tired: 0.2}}
  - name: peggy
    jitter_min: 15
    absent_day_probability: 0.05
    weekly:
      mon:
        - {from: "09:30", to: "10:00", psl: desk_peggy, contexts: {concentrating: 0.7, neutral: 0.2, relaxed: 0.1}}
        - {from: "10:00", to: "10:15", psl: sofa_1, contexts: {relaxed: 0.6, social: 0.4}}
        - {from: "10:15", to: "12:00", psl: desk_peggy, contexts: {concentrating: 0.7, neutral: 0.2, relaxed: 0.1}}
        - {from: "13:00", to: "14:30", psl: desk_peggy, contexts: {tired: 0.6, concentrating: 0.3, neutral: 0.1}}
        - {from: "14:30", to: "16:00", psl: desk_peggy, contexts: {concentrating: 0.6, neutral: 0.2, tired: 0.2}}
        - {from: "16:00", to: "16:15", psl: sofa_1, contexts: {relaxed: 0.6, social: 0.4}}
        - {from: "16:15", to: "18:00", psl: desk_peggy, contexts: {concentrating: 0.6, neutral: 0.2, tired: 0.2}}
      tue:
        - {from: "09:30", to: "10:00", psl: desk_peggy, contexts: {concentrating: 0.7, neutral: 0.2, relaxed: 0.1}}
        - {from: "10:00", to: "10:15", psl: sofa_1, contexts: {relaxed: 0.6, social: 0.4}}
        - {from: "10:15", to: "12:00", psl: desk_peggy, contexts: {concentrating: 0.7, neutral: 0.2, relaxed: 0.1}}
        - {from: "13:00", to: "14:30", psl: desk_peggy, contexts: {tired: 0.6, concentrating: 0.3, neutral: 0.1}}
        - {from: "14:30", to: "16:00", psl: desk_peggy, contexts: {concentrating: 0.6, neutral: 0.2, tired: 0.2}}
        - {from: "16:00", to: "16:15", psl: sofa_1, contexts: {relaxed: 0.6, social: 0.4}}
        - {from: "16:15", to: "18:00", psl: desk_peggy, contexts: {concentrating: 0.6, neutral: 0.2, tired: 0.2}}
      wed:
        - {from: "09:30", to: "10:00", psl: desk_peggy, contexts: {concentrating: 0.7, neutral: 0.2, relaxed: 0.1}}
        - {from: "10:00", to: "10:15", psl: sofa_1, contexts: {relaxed: 0.6, social: 0.4}}
        - {from: "10:15", to: "12:00", psl: desk_peggy, contexts: {concentrating: 0.7, neutral: 0.2, relaxed: 0.1}}
        - {from: "13:00", to: "14:30", psl: desk_peggy, contexts: {tired: 0.6, concentrating: 0.3, neutral: 0.1}}
        - {from: "14:30", to: "15:00", psl: desk_peggy, contexts: {concentrating: 0.6, neutral: 0.2, tired: 0.2}}
        - {from: "15:00", to: "15:40", psl: meeting2_d, contexts: {neutral: 0.7, concentrating: 0.3}}
        - {from: "15:40", to: "16:00", psl: meeting2_d, contexts: {social: 0.8, relaxed: 0.2}}
        - {from: "16:00", to: "16:15", psl: sofa_1, contexts: {relaxed: 0.6, social: 0.4}}
        - {from: "16:15", to: "18:00", psl: desk_peggy, contexts: {concentrating: 0.6, neutral: 0.2, tired: 0.2}}
      thu:
        - {from: "09:30", to: "10:00", psl: desk_peggy, contexts: {concentrating: 0.7, neutral: 0.2, relaxed: 0.1}}
        - {from: "10:00", to: "10:15", psl: sofa_1, contexts: {relaxed: 0.6, social: 0.4}}
        - {from: "10:15", to: "12:00", psl: desk_peggy, contexts: {concentrating: 0.7, neutral: 0.2, relaxed: 0.1}}
        - {from: "13:00", to: "14:30", psl: desk_peggy, contexts: {tired: 0.6, concentrating: 0.3, neutral: 0.1}}
        - {from: "14:30", to: "16:00", psl: desk_peggy, contexts: {concentrating: 0.6, neutral: 0.2, tired: 0.2}}
        - {from: "16:00", to: "16:15", psl: sofa_1, contexts: {relaxed: 0.6, social: 0.4}}
        - {from: "16:15", to: "18:00", psl: desk_peggy, contexts: {concentrating: 0.6, neutral: 0.2, tired: 0.2}}
      fri:
        - {from: "09:30", to: "10:00", psl: desk_peggy, contexts: {concentrating: 0.7, neutral: 0.2, relaxed: 0.1}}
        - {from: "10:00", to: "10:15", psl: sofa_1, contexts: {relaxed: 0.6, social: 0.4}}
        - {from: "10:15", to: "12:00", psl: desk_peggy, contexts: {concentrating: 0.7, neutral: 0.2, relaxed: 0.1}}
        - {from: "13:00", to: "14:30", psl: desk_peggy, contexts: {tired: 0.6, concentrating: 0.3, neutral: 0.1}}
        - {from: "14:30", to: "16:00", psl: desk_peggy, contexts: {concentrating: 0.6, neutral: 0.2, tired: 0.2}}
        - {from: "16:00", to: "16:15", psl: sofa_1, contexts: {relaxed: 0.6, social: 0.4}}
        - {from: "16:15", to: "18:00", psl: desk_peggy, contexts: {concentrating: 0.6, neutral: 0.2, tired: 0.2}}
  - name: quinn
    jitter_min: 10
    absent_day_probability: 0.05
    weekly:
      mon:
        - {from: "09:15", to: "10:15", psl: desk_quinn, contexts: {concentrating: 0.7, neutral: 0.2, relaxed: 0.1}}
        - {from: "10:15", to: "10:30", psl: sofa_2, contexts: {relaxed: 0.6, social: 0.4}}
        - {from: "10:30", to: "12:00", psl: desk_quinn, contexts: {concentrating: 0.7, neutral: 0.2, relaxed: 0.1}}
        - {from: "13:00", to: "14:30", psl: desk_quinn, contexts: {tired: 0.6, concentrating: 0.3, neutral: 0.1}}
        - {from: "14:30", to: "15:30", psl: desk_quinn, contexts: {concentrating: 0.6, neutral: 0.2, tired: 0.2}}
        - {from: "15:30", to: "15:45", psl: sofa_2, contexts: {relaxed: 0.6, social: 0.4}}
        - {from: "15:45", to: "17:00", psl: desk_quinn, contexts: {concentrating: 0.6, neutral: 0.2, tired: 0.2}}
      tue:
        - {from: "09:15", to: "10:15", psl: desk_quinn, contexts: {concentrating: 0.7, neutral: 0.2, relaxed: 0.1}}
        - {from: "10:15", to: "10:30", psl: sofa_2, contexts: {relaxed: 0.6, social: 0.4}}
        - {from: "10:30", to: "12:00", psl: desk_quinn, contexts: {concentrating: 0.7, neutral: 0.2, relaxed: 0.1}}
        - {from: "13:00", to: "14:30", psl: desk_quinn, contexts: {tired: 0.6, concentrating: 0.3, neutral: 0.1}}
        - {from: "14:30", to: "15:30", psl: desk_quinn, contexts: {concentrating: 0.6, neutral: 0.2, tired: 0.2}}
        - {from: "15:30", to: "15:45", psl: sofa_2, contexts: {relaxed: 0.6, social: 0.4}}
        - {from: "15:45", to: "17:00", psl: desk_quinn, contexts: {concentrating: 0.6, neutral: 0.2, tired: 0.2}}
      wed:
        - {from: "09:15", to: "10:15", psl: desk_quinn, contexts: {concentrating: 0.7, neutral: 0.2, relaxed: 0.1}}
        - {from: "10:15", to: "10:30", psl: sofa_2, contexts: {relaxed: 0.6, social: 0.4}}
        - {from: "10:30", to: "12:00", psl: desk_quinn, contexts: {concentrating: 0.7, neutral: 0.2, relaxed: 0.1}}
        - {from: "13:00", to: "14:30", psl: desk_quinn, contexts: {tired: 0.6, concentrating: 0.3, neutral: 0.1}}
        - {from: "14:30", to: "15:30", psl: desk_quinn, contexts: {concentrating: 0.6, neutral: 0.2, tired: 0.2}}
        - {from: "15:30", to: "15:45", psl: sofa_2, contexts: {relaxed: 0.6, social: 0.4}}
        - {from: "15:45", to: "17:00", psl: desk_quinn, contexts: {concentrating: 0.6, neutral: 0.2, tired: 0.2}}
      thu:
        - {from: "09:15", to: "10:15", psl: desk_quinn, contexts: {concentrating: 0.7, neutral: 0.2, relaxed: 0.1}}
        - {from: "10:15", to: "10:30", psl: sofa_2, contexts: {relaxed: 0.6, social: 0.4}}
        - {from: "10:30", to: "12:00", psl: desk_quinn, contexts: {concentrating: 0.7, neutral: 0.2, relaxed: 0.1}}
        - {from: "13:00", to: "14:00", psl: desk_quinn, contexts: {tired: 0.6, concentrating: 0.3, neutral: 0.1}}
        - {from: "14:00", to: "14:40", psl: meeting1_a, contexts: {neutral: 0.7, concentrating: 0.3}}
        - {from: "14:40", to: "15:00", psl: meeting1_a, contexts: {social: 0.8, relaxed: 0.2}}
        - {from: "15:00", to: "15:30", psl: desk_quinn, contexts: {concentrating: 0.6, neutral: 0.2, tired: 0.2}}
        - {from: "15:30", to: "15:45", psl: sofa_2, contexts: {relaxed: 0.6, social: 0.4}}
        - {from: "15:45", to: "17:00", psl: desk_quinn, contexts: {concentrating: 0.6, neutral: 0.2, tired: 0.2}}
      fri:
        - {from: "09:15", to: "10:15", psl: desk_quinn, contexts: {concentrating: 0.7, neutral: 0.2, relaxed: 0.1}}
        - {from: "10:15", to: "10:30", psl: sofa_2, contexts: {relaxed: 0.6, social: 0.4}}
        - {from: "10:30", to: "12:00", psl: desk_quinn, contexts: {concentrating: 0.7, neutral: 0.2, relaxed: 0.1}}
        - {from: "13:00", to: "14:30", psl: desk_quinn, contexts: {tired: 0.6, concentrating: 0.3, neutral: 0.1}}
        - {from: "14:30", to: "15:30", psl: desk_quinn, contexts: {concentrating: 0.6, neutral: 0.2, tired: 0.2}}
        - {from: "15:30", to: "15:45", psl: sofa_2, contexts: {relaxed: 0.6, social: 0.4}}
        - {from: "15:45", to: "17:00", psl: desk_quinn, contexts: {concentrating: 0.6, neutral: 0.2, tired: 0.2}}
  - name: rupert
    jitter_min: 15
    absent_day_probability: 0.05
    weekly:
      mon:
        - {from: "08:45", to: "10:30", psl: desk_rupert, contexts: {concentrating: 0.7, neutral: 0.2, relaxed: 0.1}}
        - {from: "10:30", to: "10:45", psl: sofa_3, contexts: {relaxed: 0.6, social: 0.4}}
        - {from: "10:45", to: "12:00", psl: desk_rupert, contexts: {concentrating: 0.7, neutral: 0.2, relaxed: 0.1}}
        - {from: "13:00", to: "13:30", psl: sofa_1, contexts: {napping: 0.8, tired: 0.2}}
        - {from: "13:30", to: "14:30", psl: desk_rupert, contexts: {tired: 0.6, concentrating: 0.3, neutral: 0.1}}
        - {from: "14:30", to: "15:40", psl: desk_rupert, contexts: {concentrating: 0.6, neutral: 0.2, tired: 0.2}}
        - {from: "15:40", to: "15:55", psl: sofa_3, contexts: {relaxed: 0.6, social: 0.4}}
        - {from: "15:55", to: "17:00", psl: desk_rupert, contexts: {concentrating: 0.6, neutral: 0.2, tired: 0.2}}
      tue:
        - {from: "08:45", to: "10:30", psl: desk_rupert, contexts: {concentrating: 0.7, neutral: 0.2, relaxed: 0.1}}
        - {from: "10:30", to: "10:45", psl: sofa_3, contexts: {relaxed: 0.6, social: 0.4}}
        - {from: "10:45", to: "12:00", psl: desk_rupert, contexts: {concentrating: 0.7, neutral: 0.2, relaxed: 0.1}}
        - {from: "13:00", to: "13:30", psl: sofa_1, contexts: {napping: 0.8, tired: 0.2}}
        - {from: "13:30", to: "14:30", psl: desk_rupert, contexts: {tired: 0.6, concentrating: 0.3, neutral: 0.1}}
        - {from: "14:30", to: "15:40", psl: desk_rupert, contexts: {concentrating: 0.6, neutral: 0.2, tired: 0.2}}
        - {from: "15:40", to: "15:55", psl: sofa_3, contexts: {relaxed: 0.6, social: 0.4}}
        - {from: "15:55", to: "17:00", psl: desk_rupert, contexts: {concentrating: 0.6, neutral: 0.2, tired: 0.2}}
      wed:
        - {from: "08:45", to: "10:30", psl: desk_rupert, contexts: {concentrating: 0.7, neutral: 0.2, relaxed: 0.1}}
        - {from: "10:30", to: "10:45", psl: sofa_3, contexts: {relaxed: 0.6, social: 0.4}}
        - {from: "10:45", to: "12:00", psl: desk_rupert, contexts: {concentrating: 0.7, neutral: 0.2, relaxed: 0.1}}
        - {from: "13:00", to: "13:30", psl: sofa_1, contexts: {napping: 0.8, tired: 0.2}}
        - {from: "13:30", to: "14:30", psl: desk_rupert, contexts: {tired: 0.6, concentrating: 0.3, neutral: 0.1}}
        - {from: "14:30", to: "15:40", psl: desk_rupert, contexts: {concentrating: 0.6, neutral: 0.2, tired: 0.2}}
        - {from: "15:40", to: "15:55", psl: sofa_3, contexts: {relaxed: 0.6, social: 0.4}}
        - {from: "15:55", to: "17:00", psl: desk_rupert, contexts: {concentrating: 0.6, neutral: 0.2, tired: 0.2}}
      thu:
        - {from: "08:45", to: "10:30", psl: desk_rupert, contexts: {concentrating: 0.7, neutral: 0.2, relaxed: 0.1}}
        - {from: "10:30", to: "10:45", psl: sofa_3, contexts: {relaxed: 0.6, social: 0.4}}
        - {from: "10:45", to: "12:00", psl: desk_rupert, contexts: {concentrating: 0.7, neutral: 0.2, relaxed: 0.1}}
        - {from: "13:00", to: "13:30", psl: sofa_1, contexts: {napping: 0.8, tired: 0.2}}
        - {from: "13:30", to: "14:00", psl: desk_rupert, contexts: {tired: 0.6, concentrating: 0.3, neutral: 0.1}}
        - {from: "14:00", to: "14:40", psl: meeting1_b, contexts: {neutral: 0.7, concentrating: 0.3}}
        - {from: "14:40", to: "15:00", psl: meeting1_b, contexts: {social: 0.8, relaxed: 0.2}}
        - {from: "15:00", to: "15:40", psl: desk_rupert, contexts: {concentrating: 0.6, neutral: 0.2, tired: 0.2}}
        - {from: "15:40", to: "15:55", psl: sofa_3, contexts: {relaxed: 0.6, social: 0.4}}
        - {from: "15:55", to: "17:00", psl: desk_rupert, contexts: {concentrating: 0.6, neutral: 0.2, tired: 0.2}}
      fri:
        - {from: "08:45", to: "10:30", psl: desk_rupert, contexts: {concentrating: 0.7, neutral: 0.2, relaxed: 0.1}}
        - {from: "10:30", to: "10:45", psl: sofa_3, contexts: {relaxed: 0.6, social: 0.4}}
        - {from: "10:45", to: "12:00", psl: desk_rupert, contexts: {concentrating: 0.7, neutral: 0.2, relaxed: 0.1}}
        - {from: "13:00", to: "13:30", psl: sofa_1, contexts: {napping: 0.8, tired: 0.2}}
        - {from: "13:30", to: "14:30", psl: desk_rupert, contexts: {tired: 0.6, concentrating: 0.3, neutral: 0.1}}
        - {from: "14:30", to: "15:40", psl: desk_rupert, contexts: {concentrating: 0.6, neutral: 0.2, tired: 0.2}}
        - {from: "15:40", to: "15:55", psl: sofa_3, contexts: {relaxed: 0.6, social: 0.4}}
        - {from: "15:55", to: "17:00", psl: desk_rupert, contexts: {concentrating: 0.6, neutral: 0.2, tired: 0.2}}
  - name: sybil
    jitter_min: 10
    absent_day_probability: 0.05
    weekly:
      mon:
        - {from: "09:30", to: "10:45", psl: desk_sybil, contexts: {concentrating: 0.7, neutral: 0.2, relaxed: 0.1}}
        - {from: "10:45", to: "11:00", psl: sofa_1, contexts: {relaxed: 0.6, social: 0.4}}
        - {from: "11:00", to: "12:00", psl: desk_sybil, contexts: {concentrating: 0.7, neutral: 0.2, relaxed: 0.1}}
        - {from: "13:00", to: "14:30", psl: desk_sybil, contexts: {tired: 0.6, concentrating: 0.3, neutral: 0.1}}
        - {from: "14:30", to: "15:50", psl: desk_sybil, contexts: {concentrating: 0.6, neutral: 0.2, tired: 0.2}}
        - {from: "15:50", to: "16:05", psl: sofa_1, contexts: {relaxed: 0.6, social: 0.4}}
        - {from: "16:05", to: "18:30", psl: desk_sybil, contexts: {concentrating: 0.6, neutral: 0.2, tired: 0.2}}
      tue:
        - {from: "09:30", to: "10:45", psl: desk_sybil, contexts: {concentrating: 0.7, neutral: 0.2, relaxed: 0.1}}
        - {from: "10:45", to: "11:00", psl: sofa_1, contexts: {relaxed: 0.6, social: 0.4}}
        - {from: "11:00", to: "12:00", psl: desk_sybil, contexts: {concentrating: 0.7, neutral: 0.2, relaxed: 0.1}}
        - {from: "13:00", to: "14:30", psl: desk_sybil, contexts: {tired: 0.6, concentrating: 0.3, neutral: 0.1}}
        - {from: "14:30", to: "15:50", psl: desk_sybil, contexts: {concentrating: 0.6, neutral: 0.2, tired: 0.2}}
        - {from: "15:50", to: "16:05", psl: sofa_1, contexts: {relaxed: 0.6, social: 0.4}}
        - {from: "16:05", to: "18:30", psl: desk_sybil, contexts: {concentrating: 0.6, neutral: 0.2, tired: 0.2}}
      wed:
        - {from: "09:30", to: "10:45", psl: desk_sybil, contexts: {concentrating: 0.7, neutral: 0.2, relaxed: 0.1}}
        - {from: "10:45", to: "11:00", psl: sofa_1, contexts: {relaxed: 0.6, social: 0.4}}
        - {from: "11:00", to: "12:00", psl: desk_sybil, contexts: {concentrating: 0.7, neutral: 0.2, relaxed: 0.1}}
        - {from: "13:00", to: "14:30", psl: desk_sybil, contexts: {tired: 0.6, concentrating: 0.3, neutral: 0.1}}
        - {from: "14:30", to: "15:50", psl: desk_sybil, contexts: {concentrating: 0.6, neutral: 0.2, tired: 0.2}}
        - {from: "15:50", to: "16:05", psl: sofa_1, contexts: {relaxed: 0.6, social: 0.4}}
        - {from: "16:05", to: "18:30", psl: desk_sybil, contexts: {concentrating: 0.6, neutral: 0.2, tired: 0.2}}
      thu:
        - {from: "09:30", to: "10:45", psl: desk_sybil, contexts: {concentrating: 0.7, neutral: 0.2, relaxed: 0.1}}
        - {from: "10:45", to: "11:00", psl: sofa_1, contexts: {relaxed: 0.6, social: 0.4}}
        - {from: "11:00", to: "12:00", psl: desk_sybil, contexts: {concentrating: 0.7, neutral: 0.2, relaxed: 0.1}}
        - {from: "13:00", to: "14:00", psl: desk_sybil, contexts: {tired: 0.6, concentrating: 0.3, neutral: 0.1}}
        - {from: "14:00", to: "14:40", psl: meeting1_c, contexts: {neutral: 0.7, concentrating: 0.3}}
        - {from: "14:40", to: "15:00", psl: meeting1_c, contexts: {social: 0.8, relaxed: 0.2}}
        - {from: "15:00", to: "15:50", psl: desk_sybil, contexts: {concentrating: 0.6, neutral: 0.2, tired: 0.2}}
        - {from: "15:50", to: "16:05", psl: sofa_1, contexts: {relaxed: 0.6, social: 0.4}}
        - {from: "16:05", to: "18:30", psl: desk_sybil, contexts: {concentrating: 0.6, neutral: 0.2, tired: 0.2}}
      fri:
        - {from: "09:30", to: "10:45", psl: desk_sybil, contexts: {concentrating: 0.7, neutral: 0.2, relaxed: 0.1}}
        - {from: "10:45", to: "11:00", psl: sofa_1, contexts: {relaxed: 0.6, social: 0.4}}
        - {from: "11:00", to: "12:00", psl: desk_sybil, contexts: {concentrating: 0.7, neutral: 0.2, relaxed: 0.1}}
        - {from: "13:00", to: "14:30", psl: desk_sybil, contexts: {tired: 0.6, concentrating: 0.3, neutral: 0.1}}
        - {from: "14:30", to: "15:50", psl: desk_sybil, contexts: {concentrating: 0.6, neutral: 0.2, tired: 0.2}}
        - {from: "15:50", to: "16:05", psl: sofa_1, contexts: {relaxed: 0.6, social: 0.4}}
        - {from: "16:05", to: "18:30", psl: desk_sybil, contexts: {concentrating: 0.6, neutral: 0.2, tired: 0.2}}
  - name: trent
    jitter_min: 15
    absent_day_probability: 0.05
    weekly:
      mon:
        - {from: "08:45", to: "11:00", psl: desk_trent, contexts: {concentrating: 0.7, neutral: 0.2, relaxed: 0.1}}
        - {from: "11:00", to: "11:15", psl: sofa_2, contexts: {relaxed: 0.6, social: 0.4}}
        - {from: "11:15", to: "12:00", psl: desk_trent, contexts: {concentrating: 0.7, neutral: 0.2, relaxed: 0.1}}
        - {from: "13:00", to: "14:30", psl: desk_trent, contexts: {tired: 0.6, concentrating: 0.3, neutral: 0.1}}
        - {from: "14:30", to: "16:00", psl: desk_trent, contexts: {concentrating: 0.6, neutral: 0.2, tired: 0.2}}
        - {from: "16:00", to: "16:15", psl: sofa_2, contexts: {relaxed: 0.6, social: 0.4}}
        - {from: "16:15", to: "17:30", psl: desk_trent, contexts: {concentrating: 0.6, neutral: 0.2, tired: 0.2}}
      tue:
        - {from: "08:45", to: "11:00", psl: desk_trent, contexts: {concentrating: 0.7, neutral: 0.2, relaxed: 0.1}}
        - {from: "11:00", to: "11:15", psl: sofa_2, contexts: {relaxed: 0.6, social: 0.4}}
        - {from: "11:15", to: "12:00", psl: desk_trent, contexts: {concentrating: 0.7, neutral: 0.2, relaxed: 0.1}}
        - {from: "13:00", to: "14:30", psl: desk_trent, contexts: {tired: 0.6, concentrating: 0.3, neutral: 0.1}}
        - {from: "14:30", to: "16:00", psl: desk_trent, contexts: {concentrating: 0.6, neutral: 0.2, tired: 0.2}}
        - {from: "16:00", to: "16:15", psl: sofa_2, contexts: {relaxed: 0.6, social: 0.4}}
        - {from: "16:15", to: "17:30", psl: desk_trent, contexts: {concentrating: 0.6, neutral: 0.2, tired: 0.2}}
      wed:
        - {from: "08:45", to: "11:00", psl: desk_trent, contexts: {concentrating: 0.7, neutral: 0.2, relaxed: 0.1}}
        - {from: "11:00", to: "11:15", psl: sofa_2, contexts: {relaxed: 0.6, social: 0.4}}
        - {from: "11:15", to: "12:00", psl: desk_trent, contexts: {concentrating: 0.7, neutral: 0.2, relaxed: 0.1}}
        - {from: "13:00", to: "14:30", psl: desk_trent, contexts: {tired: 0.6, concentrating: 0.3, neutral: 0.1}}
        - {from: "14:30", to: "16:00", psl: desk_trent, contexts: {concentrating: 0.6, neutral: 0.2, tired: 0.2}}
        - {from: "16:00", to: "16:15", psl: sofa_2, contexts: {relaxed: 0.6, social: 0.4}}
        - {from: "16:15", to: "17:30", psl: desk_trent, contexts: {concentrating: 0.6, neutral: 0.2, tired: 0.2}}
      thu:
        - {from: "08:45", to: "11:00", psl: desk_trent, contexts: {concentrating: 0.7, neutral: 0.2, relaxed: 0.1}}
        - {from: "11:00", to: "11:15", psl: sofa_2, contexts: {relaxed: 0.6, social: 0.4}}
        - {from: "11:15", to: "12:00", psl: desk_trent, contexts: {concentrating: 0.7, neutral: 0.2, relaxed: 0.1}}
        - {from: "13:00", to: "14:00", psl: desk_trent, contexts: {tired: 0.6, concentrating: 0.3, neutral: 0.1}}
        - {from: "14:00", to: "14:40", psl: meeting1_d, contexts: {neutral: 0.7, concentrating: 0.3}}
        - {from: "14:40", to: "15:00", psl: meeting1_d, contexts: {social: 0.8, relaxed: 0.2}}
        - {from: "15:00", to: "16:00", psl: desk_trent, contexts: {concentrating: 0.6, neutral: 0.2, tired: 0.2}}
        - {from: "16:00", to: "16:15", psl: sofa_2, contexts: {relaxed: 0.6, social: 0.4}}
        - {from: "16:15", to: "17:30", psl: desk_trent, contexts: {concentrating: 0.6, neutral: 0.2, tired: 0.2}}
      fri:
        - {from: "08:45", to: "11:00", psl: desk_trent, contexts: {concentrating: 0.7, neutral: 0.2, relaxed: 0.1}}
        - {from: "11:00", to: "11:15", psl: sofa_2, contexts: {relaxed: 0.6, social: 0.4}}
        - {from: "11:15", to: "12:00", psl: desk_trent, contexts: {concentrating: 0.7, neutral: 0.2, relaxed: 0.1}}
        - {from: "13:00", to: "14:30", psl: desk_trent, contexts: {tired: 0.6, concentrating: 0.3, neutral: 0.1}}
        - {from: "14:30", to: "16:00", psl: desk_trent, contexts: {concentrating: 0.6, neutral: 0.2, tired: 0.2}}
        - {from: "16:00", to: "16:15", psl: sofa_2, contexts: {relaxed: 0.6, social: 0.4}}
        - {from: "16:15", to: "17:30", psl: desk_trent, contexts: {concentrating: 0.6, neutral: 0.2, tired: 0.2}}
  - name: ursula
    jitter_min: 10
    absent_day_probability: 0.05
    weekly:
      mon:
        - {from: "09:15", to: "10:00", psl: desk_ursula, contexts: {concentrating: 0.7, neutral: 0.2, relaxed: 0.1}}
        - {from: "10:00", to: "10:15", psl: sofa_3, contexts: {relaxed: 0.6, social: 0.4}}
        - {from: "10:15", to: "12:00", psl: desk_ursula, contexts: {concentrating: 0.7, neutral: 0.2, relaxed: 0.1}}
        - {from: "13:00", to: "14:30", psl: desk_ursula, contexts: {tired: 0.6, concentrating: 0.3, neutral: 0.1}}
        - {from: "14:30", to: "15:30", psl: desk_ursula, contexts: {concentrating: 0.6, neutral: 0.2, tired: 0.2}}
        - {from: "15:30", to: "15:45", psl: sofa_3, contexts: {relaxed: 0.6, social: 0.4}}
        - {from: "15:45", to: "17:15", psl: desk_ursula, contexts: {concentrating: 0.6, neutral: 0.2, tired: 0.2}}
      tue:
        - {from: "09:15", to: "10:00", psl: desk_ursula, contexts: {concentrating: 0.7, neutral: 0.2, relaxed: 0.1}}
        - {from: "10:00", to: "10:15", psl: sofa_3, contexts: {relaxed: 0.6, social: 0.4}}
        - {from: "10:15", to: "12:00", psl: desk_ursula, contexts: {concentrating: 0.7, neutral: 0.2, relaxed: 0.1}}
        - {from: "13:00", to: "14:30", psl: desk_ursula, contexts: {tired: 0.6, concentrating: 0.3, neutral: 0.1}}
        - {from: "14:30", to: "15:30", psl: desk_ursula, contexts: {concentrating: 0.6, neutral: 0.2, tired: 0.2}}
        - {from: "15:30", to: "15:45", psl: sofa_3, contexts: {relaxed: 0.6, social: 0.4}}
        - {from: "15:45", to: "17:15", psl: desk_ursula, contexts: {concentrating: 0.6, neutral: 0.2, tired: 0.2}}
      wed:
        - {from: "09:15", to: "10:00", psl: desk_ursula, contexts: {concentrating: 0.7, neutral: 0.2, relaxed: 0.1}}
        - {from: "10:00", to: "10:15", psl: sofa_3, contexts: {relaxed: 0.6, social: 0.4}}
        - {from: "10:15", to: "12:00", psl: desk_ursula, contexts: {concentrating: 0.7, neutral: 0.2, relaxed: 0.1}}
        - {from: "13:00", to: "14:30", psl: desk_ursula, contexts: {tired: 0.6, concentrating: 0.3, neutral: 0.1}}
        - {from: "14:30", to: "15:30", psl: desk_ursula, contexts: {concentrating: 0.6, neutral: 0.2, tired: 0.2}}
        - {from: "15:30", to: "15:45", psl: sofa_3, contexts: {relaxed: 0.6, social: 0.4}}
        - {from: "15:45", to: "17:15", psl: desk_ursula, contexts: {concentrating: 0.6, neutral: 0.2, tired: 0.2}}
      thu:
        - {from: "09:15", to: "10:00", psl: desk_ursula, contexts: {concentrating: 0.7, neutral: 0.2, relaxed: 0.1}}
        - {from: "10:00", to: "10:15", psl: sofa_3, contexts: {relaxed: 0.6, social: 0.4}}
        - {from: "10:15", to: "12:00", psl: desk_ursula, contexts: {concentrating: 0.7, neutral: 0.2, relaxed: 0.1}}
        - {from: "13:00", to: "14:30", psl: desk_ursula, contexts: {tired: 0.6, concentrating: 0.3, neutral: 0.1}}
        - {from: "14:30", to: "15:30", psl: desk_ursula, contexts: {concentrating: 0.6, neutral: 0.2, tired: 0.2}}
        - {from: "15:30", to: "15:45", psl: sofa_3, contexts: {relaxed: 0.6, social: 0.4}}
        - {from: "15:45", to: "17:15", psl: desk_ursula, contexts: {concentrating: 0.6, neutral: 0.2, tired: 0.2}}
      fri:
        - {from: "09:15", to: "10:00", psl: desk_ursula, contexts: {concentrating: 0.7, neutral: 0.2, relaxed: 0.1}}
        - {from: "10:00", to: "10:40", psl: meeting2_a, contexts: {neutral: 0.7, concentrating: 0.3}}
        - {from: "10:40", to: "11:00", psl: meeting2_a, contexts: {social: 0.8, relaxed: 0.2}}
        - {from: "11:00", to: "12:00", psl: desk_ursula, contexts: {concentrating: 0.7, neutral: 0.2, relaxed: 0.1}}
        - {from: "13:00", to: "14:30", psl: desk_ursula, contexts: {tired: 0.6, concentrating: 0.3, neutral: 0.1}}
        - {from: "14:30", to: "15:30", psl: desk_ursula, contexts: {concentrating: 0.6, neutral: 0.2, tired: 0.2}}
        - {from: "15:30", to: "15:45", psl: sofa_3, contexts: {relaxed: 0.6, social: 0.4}}
        - {from: "15:45", to: "17:15", psl: desk_ursula, contexts: {concentrating: 0.6, neutral: 0.2, tired: 0.2}}
  - name: victor
    jitter_min: 15
    absent_day_probability: 0.05
    weekly:
      mon:
        - {from: "09:30", to: "10:15", psl: desk_victor, contexts: {concentrating: 0.7, neutral: 0.2, relaxed: 0.1}}
        - {from: "10:15", to: "10:30", psl: sofa_1, contexts: {relaxed: 0.6, social: 0.4}}
        - {from: "10:30", to: "12:00", psl: desk_victor, contexts: {concentrating: 0.7, neutral: 0.2, relaxed: 0.1}}
        - {from: "13:00", to: "14:30", psl: desk_victor, contexts: {tired: 0.6, concentrating: 0.3, neutral: 0.1}}
        - {from: "14:30", to: "15:40", psl: desk_victor, contexts: {concentrating: 0.6, neutral: 0.2, tired: 0.2}}
        - {from: "15:40", to: "15:55", psl: sofa_1, contexts: {relaxed: 0.6, social: 0.4}}
        - {from: "15:55", to: "17:00", psl: desk_victor, contexts: {concentrating: 0.6, neutral: 0.2, tired: 0.2}}
      tue:
        - {from: "09:30", to: "10:15", psl: desk_victor, contexts: {concentrating: 0.7, neutral: 0.2, relaxed: 0.1}}
        - {from: "10:15", to: "10:30", psl: sofa_1, contexts: {relaxed: 0.6, social: 0.4}}
        - {from: "10:30", to: "12:00", psl: desk_victor, contexts: {concentrating: 0.7, neutral: 0.2, relaxed: 0.1}}
        - {from: "13:00", to: "14:30", psl: desk_victor, contexts: {tired: 0.6, concentrating: 0.3, neutral: 0.1}}
        - {from: "14:30", to: "15:40", psl: desk_victor, contexts: {concentrating: 0.6, neutral: 0.2, tired: 0.2}}
        - {from: "15:40", to: "15:55", psl: sofa_1, contexts: {relaxed: 0.6, social: 0.4}}
        - {from: "15:55", to: "17:00", psl: desk_victor, contexts: {concentrating: 0.6, neutral: 0.2, tired: 0.2}}
      wed:
        - {from: "09:30", to: "10:15", psl: desk_victor, contexts: {concentrating: 0.7, neutral: 0.2, relaxed: 0.1}}
        - {from: "10:15", to: "10:30", psl: sofa_1, contexts: {relaxed: 0.6, social: 0.4}}
        - {from: "10:30", to: "12:00", psl: desk_victor, contexts: {concentrating: 0.7, neutral: 0.2, relaxed: 0.1}}
        - {from: "13:00", to: "14:30", psl: desk_victor, contexts: {tired: 0.6, concentrating: 0.3, neutral: 0.1}}
        - {from: "14:30", to: "15:40", psl: desk_victor, contexts: {concentrating: 0.6, neutral: 0.2, tired: 0.2}}
        - {from: "15:40", to: "15:55", psl: sofa_1, contexts: {relaxed: 0.6, social: 0.4}}
        - {from: "15:55", to: "17:00", psl: desk_victor, contexts: {concentrating: 0.6, neutral: 0.2, tired: 0.2}}
      thu:
        - {from: "09:30", to: "10:15", psl: desk_victor, contexts: {concentrating: 0.7, neutral: 0.2, relaxed: 0.1}}
        - {from: "10:15", to: "10:30", psl: sofa_1, contexts: {relaxed: 0.6, social: 0.4}}
        - {from: "10:30", to: "12:00", psl: desk_victor, contexts: {concentrating: 0.7, neutral: 0.2, relaxed: 0.1}}
        - {from: "13:00", to: "14:30", psl: desk_victor, contexts: {tired: 0.6, concentrating: 0.3, neutral: 0.1}}
        - {from: "14:30", to: "15:40", psl: desk_victor, contexts: {concentrating: 0.6, neutral: 0.2, tired: 0.2}}
        - {from: "15:40", to: "15:55", psl: sofa_1, contexts: {relaxed: 0.6, social: 0.4}}
        - {from: "15:55", to: "17:00", psl: desk_victor, contexts: {concentrating: 0.6, neutral: 0.2, tired: 0.2}}
      fri:
        - {from: "09:30", to: "10:00", psl: desk_victor, contexts: {concentrating: 0.7, neutral: 0.2, relaxed: 0.1}}
        - {from: "10:00", to: "10:40", psl: meeting2_b, contexts: {neutral: 0.7, concentrating: 0.3}}
        - {from: "10:40", to: "11:00", psl: meeting2_b, contexts: {social: 0.8, relaxed: 0.2}}
        - {from: "11:00", to: "12:00", psl: desk_victor, contexts: {concentrating: 0.7, neutral: 0.2, relaxed: 0.1}}
        - {from: "13:00", to: "14:30", psl: desk_victor, contexts: {tired: 0.6, concentrating: 0.3, neutral: 0.1}}
        - {from: "14:30", to: "15:40", psl: desk_victor, contexts: {concentrating: 0.6, neutral: 0.2, tired: 0.2}}
        - {from: "15:40", to: "15:55", psl: sofa_1, contexts: {relaxed: 0.6, social: 0.4}}
        - {from: "15:55", to: "17:00", psl: desk_victor, contexts: {concentrating: 0.6, neutral: 0.2, tired: 0.2}}
  - name: wendy
    jitter_min: 10
    absent_day_probability: 0.05
    weekly:
      mon:
        - {from: "09:30", to: "10:30", psl: desk_wendy, contexts: {concentrating: 0.7, neutral: 0.2, relaxed: 0.1}}
        - {from: "10:30", to: "10:45", psl: sofa_2, contexts: {relaxed: 0.6, social: 0.4}}
        - {from: "10:45", to: "12:00", psl: desk_wendy, contexts: {concentrating: 0.7, neutral: 0.2, relaxed: 0.1}}
        - {from: "13:00", to: "14:30", psl: desk_wendy, contexts: {tired: 0.6, concentrating: 0.3, neutral: 0.1}}
        - {from: "14:30", to: "15:50", psl: desk_wendy, contexts: {concentrating: 0.6, neutral: 0.2, tired: 0.2}}
        - {from: "15:50", to: "16:05", psl: sofa_2, contexts: {relaxed: 0.6, social: 0.4}}
        - {from: "16:05", to: "17:30", psl: desk_wendy, contexts: {concentrating: 0.6, neutral: 0.2, tired: 0.2}}
      tue:
        - {from: "09:30", to: "10:30", psl: desk_wendy, contexts: {concentrating: 0.7, neutral: 0.2, relaxed: 0.1}}
        - {from: "10:30", to: "10:45", psl: sofa_2, contexts: {relaxed: 0.6, social: 0.4}}
        - {from: "10:45", to: "12:00", psl: desk_wendy, contexts: {concentrating: 0.7, neutral: 0.2, relaxed: 0.1}}
        - {from: "13:00", to: "14:30", psl: desk_wendy, contexts: {tired: 0.6, concentrating: 0.3, neutral: 0.1}}
        - {from: "14:30", to: "15:50", psl: desk_wendy, contexts: {concentrating: 0.6, neutral: 0.2, tired: 0.2}}
        - {from: "15:50", to: "16:05", psl: sofa_2, contexts: {relaxed: 0.6, social: 0.4}}
        - {from: "16:05", to: "17:30", psl: desk_wendy, contexts: {concentrating: 0.6, neutral: 0.2, tired: 0.2}}
      wed:
        - {from: "09:30", to: "10:30", psl: desk_wendy, contexts: {concentrating: 0.7, neutral: 0.2, relaxed: 0.1}}
        - {from: "10:30", to: "10:45", psl: sofa_2, contexts: {relaxed: 0.6, social: 0.4}}
        - {from: "10:45", to: "12:00", psl: desk_wendy, contexts: {concentrating: 0.7, neutral: 0.2, relaxed: 0.1}}
        - {from: "13:00", to: "14:30", psl: desk_wendy, contexts: {tired: 0.6, concentrating: 0.3, neutral: 0.1}}
        - {from: "14:30", to: "15:50", psl: desk_wendy, contexts: {concentrating: 0.6, neutral: 0.2, tired: 0.2}}
        - {from: "15:50", to: "16:05", psl: sofa_2, contexts: {relaxed: 0.6, social: 0.4}}
        - {from: "16:05", to: "17:30", psl: desk_wendy, contexts: {concentrating: 0.6, neutral: 0.2, tired: 0.2}}
      thu:
        - {from: "09:30", to: "10:30", psl: desk_wendy, contexts: {concentrating: 0.7, neutral: 0.2, relaxed: 0.1}}
        - {from: "10:30", to: "10:45", psl: sofa_2, contexts: {relaxed: 0.6, social: 0.4}}
        - {from: "10:45", to: "12:00", psl: desk_wendy, contexts: {concentrating: 0.7, neutral: 0.2, relaxed: 0.1}}
        - {from: "13:00", to: "14:30", psl: desk_wendy, contexts: {tired: 0.6, concentrating: 0.3, neutral: 0.1}}
        - {from: "14:30", to: "15:50", psl: desk_wendy, contexts: {concentrating: 0.6, neutral: 0.2, tired: 0.2}}
        - {from: "15:50", to: "16:05", psl: sofa_2, contexts: {relaxed: 0.6, social: 0.4}}
        - {from: "16:05", to: "17:30", psl: desk_wendy, contexts: {concentrating: 0.6, neutral: 0.2, tired: 0.2}}
      fri:
        - {from: "09:30", to: "10:00", psl: desk_wendy, contexts: {concentrating: 0.7, neutral: 0.2, relaxed: 0.1}}
        - {from: "10:00", to: "10:40", psl: meeting2_c, contexts: {neutral: 0.7, concentrating: 0.3}}
        - {from: "10:40", to: "11:00", psl: meeting2_c, contexts: {social: 0.8, relaxed: 0.2}}
        - {from: "11:00", to: "12:00", psl: desk_wendy, contexts: {concentrating: 0.7, neutral: 0.2, relaxed: 0.1}}
        - {from: "13:00", to: "14:30", psl: desk_wendy, contexts: {tired: 0.6, concentrating: 0.3, neutral: 0.1}}
        - {from: "14:30", to: "15:50", psl: desk_wendy, contexts: {concentrating: 0.6, neutral: 0.2, tired: 0.2}}
        - {from: "15:50", to: "16:05", psl: sofa_2, contexts: {relaxed: 0.6, social: 0.4}}
        - {from: "16:05", to: "17:30", psl: desk_wendy, contexts: {concentrating: 0.6, neutral: 0.2, tired: 0.2}}
  - name: xavier
    jitter_min: 15
    absent_day_probability: 0.05
    weekly:
      mon:
        - {from: "09:30", to: "10:45", psl: desk_xavier, contexts: {concentrating: 0.7, neutral: 0.2, relaxed: 0.1}}
        - {from: "10:45", to: "11:00", psl: sofa_3, contexts: {relaxed: 0.6, social: 0.4}}
        - {from: "11:00", to: "12:00", psl: desk_xavier, contexts: {concentrating: 0.7, neutral: 0.2, relaxed: 0.1}}
        - {from: "13:00", to: "14:30", psl: desk_xavier, contexts: {tired: 0.6, concentrating: 0.3, neutral: 0.1}}
        - {from: "14:30", to: "16:00", psl: desk_xavier, contexts: {concentrating: 0.6, neutral: 0.2, tired: 0.2}}
        - {from: "16:00", to: "16:15", psl: sofa_3, contexts: {relaxed: 0.6, social: 0.4}}
        - {from: "16:15", to: "18:30", psl: desk_xavier, contexts: {concentrating: 0.6, neutral: 0.2, tired: 0.2}}
      tue:
        - {from: "09:30", to: "10:45", psl: desk_xavier, contexts: {concentrating: 0.7, neutral: 0.2, relaxed: 0.1}}
        - {from: "10:45", to: "11:00", psl: sofa_3, contexts: {relaxed: 0.6, social: 0.4}}
        - {from: "11:00", to: "12:00", psl: desk_xavier, contexts: {concentrating: 0.7, neutral: 0.2, relaxed: 0.1}}
        - {from: "13:00", to: "14:30", psl: desk_xavier, contexts: {tired: 0.6, concentrating: 0.3, neutral: 0.1}}
        - {from: "14:30", to: "16:00", psl: desk_xavier, contexts: {concentrating: 0.6, neutral: 0.2, tired: 0.2}}
        - {from: "16:00", to: "16:15", psl: sofa_3, contexts: {relaxed: 0.6, social: 0.4}}
        - {from: "16:15", to: "18:30", psl: desk_xavier, contexts: {concentrating: 0.6, neutral: 0.2, tired: 0.2}}
      wed:
        - {from: "09:30", to: "10:45", psl: desk_xavier, contexts: {concentrating: 0.7, neutral: 0.2, relaxed: 0.1}}
        - {from: "10:45", to: "11:00", psl: sofa_3, contexts: {relaxed: 0.6, social: 0.4}}
        - {from: "11:00", to: "12:00", psl: desk_xavier, contexts: {concentrating: 0.7, neutral: 0.2, relaxed: 0.1}}
        - {from: "13:00", to: "14:30", psl: desk_xavier, contexts: {tired: 0.6, concentrating: 0.3, neutral: 0.1}}
        - {from: "14:30", to: "16:00", psl: desk_xavier, contexts: {concentrating: 0.6, neutral: 0.2, tired: 0.2}}
        - {from: "16:00", to: "16:15", psl: sofa_3, contexts: {relaxed: 0.6, social: 0.4}}
        - {from: "16:15", to: "18:30", psl: desk_xavier, contexts: {concentrating: 0.6, neutral: 0.2, tired: 0.2}}
      thu:
        - {from: "09:30", to: "10:45", psl: desk_xavier, contexts: {concentrating: 0.7, neutral: 0.2, relaxed: 0.1}}
        - {from: "10:45", to: "11:00", psl: sofa_3, contexts: {relaxed: 0.6, social: 0.4}}
        - {from: "11:00", to: "12:00", psl: desk_xavier, contexts: {concentrating: 0.7, neutral: 0.2, relaxed: 0.1}}
        - {from: "13:00", to: "14:30", psl: desk_xavier, contexts: {tired: 0.6, concentrating: 0.3, neutral: 0.1}}
        - {from: "14:30", to: "16:00", psl: desk_xavier, contexts: {concentrating: 0.6, neutral: 0.2, tired: 0.2}}
        - {from: "16:00", to: "16:15", psl: sofa_3, contexts: {relaxed: 0.6, social: 0.4}}
        - {from: "16:15", to: "18:30", psl: desk_xavier, contexts: {concentrating: 0.6, neutral: 0.2, tired: 0.2}}
      fri:
        - {from: "09:30", to: "10:00", psl: desk_xavier, contexts: {concentrating: 0.7, neutral: 0.2, relaxed: 0.1}}
        - {from: "10:00", to: "10:40", psl: meeting2_d, contexts: {neutral: 0.7, concentrating: 0.3}}
        - {from: "10:40", to: "11:00", psl: meeting2_d, contexts: {social: 0.8, relaxed: 0.2}}
        - {from: "11:00", to: "12:00", psl: desk_xavier, contexts: {concentrating: 0.7, neutral: 0.2, relaxed: 0.1}}
        - {from: "13:00", to: "14:30", psl: desk_xavier, contexts: {tired: 0.6, concentrating: 0.3, neutral: 0.1}}
        - {from: "14:30", to: "16:00", psl: desk_xavier, contexts: {concentrating: 0.6, neutral: 0.2, tired: 0.2}}
        - {from: "16:00", to: "16:15", psl: sofa_3, contexts: {relaxed: 0.6, social: 0.4}}
        - {from: "16:15", to: "18:30", psl: desk_xavier, contexts: {concentrating: 0.6, neutral: 0.2, tired: 0.2}}
calls: []
call_rate_per_hour: 0.5
robot:
  start: [5.40, 30.00, 1.5708]
  speed_m_s: 0.6
  radius_m: 0.25
  fov_rad: 1.2
  range_m: 6.0
  # The camera also observes while the robot drives, every 2 s (1.2 m at 0.6 m/s), not only at
  # the 60 s ticks; see configs/simulate-large-office.yaml for what it is worth.
  sense_interval_s: 2
  sensing: {diagonal: 0.8}
