# The fallback office world when the Willow map is absent: sim::DrawOffice(8) (24 m x 14 m at
# 0.05 m; office.yaml + office.pgm, written once by SaveOccupancyGrid). Format: lib/hsm/sim/world.h.
# 8 people, a desk each: desk_ana..desk_dan in the four offices (y 8..14), desk_eva..desk_hana in
# the open area (x 16..24, y 0..6); a meeting room with four seats round the table (x 2..6, y
# 2.4..3.6), a sofa corner (sofa_*) and the kitchen counter K. Routines as configs/worlds/willow:
# weekdays 8:30-9:30 to 17:00-18:30, breaks on the sofa, lunch away, a tired dip after lunch,
# one weekly meeting per group of four, one napper; one person on Saturday mornings.
labels: [concentrating, tired, relaxed, napping, social, neutral]
map: office.yaml
day: {start: "08:00", end: "19:00"}
step_s: 60
psls:
  - {name: desk_ana, pose: [3.00, 11.60, 1.5708], sides: [left, right], serve_distance_m: 0.7}
  - {name: desk_ben, pose: [9.00, 11.60, 1.5708], sides: [left, right], serve_distance_m: 0.7}
  - {name: desk_chloe, pose: [15.00, 11.60, 1.5708], sides: [left, right], serve_distance_m: 0.7}
  - {name: desk_dan, pose: [21.00, 11.60, 1.5708], sides: [left, right], serve_distance_m: 0.7}
  - {name: desk_eva, pose: [17.50, 2.20, -1.5708], sides: [left, right], serve_distance_m: 0.7}
  - {name: desk_femi, pose: [19.50, 2.20, -1.5708], sides: [left, right], serve_distance_m: 0.7}
  - {name: desk_gus, pose: [21.50, 2.20, -1.5708], sides: [left, right], serve_distance_m: 0.7}
  - {name: desk_hana, pose: [23.00, 2.20, -1.5708], sides: [left, right], serve_distance_m: 0.7}
  - {name: meeting_a, pose: [3.00, 4.20, -1.5708], sides: [left, right], serve_distance_m: 0.7}
  - {name: meeting_b, pose: [5.00, 4.20, -1.5708], sides: [left, right], serve_distance_m: 0.7}
  - {name: meeting_c, pose: [3.00, 1.80, 1.5708], sides: [left, right], serve_distance_m: 0.7}
  - {name: meeting_d, pose: [5.00, 1.80, 1.5708], sides: [left, right], serve_distance_m: 0.7}
  - {name: sofa_1, pose: [14.50, 4.50, 3.1416], sides: [left, right], serve_distance_m: 0.7}
  - {name: sofa_2, pose: [14.50, 3.20, 3.1416], sides: [left, right], serve_distance_m: 0.7}
service_points:
  - {name: K, pose: [12.00, 2.00, -1.5708], items: [coffee, snack]}
people:
  - name: ana
    jitter_min: 10
    absent_day_probability: 0.05
    weekly:
      mon:
        - {from: "09:15", to: "10:00", psl: desk_ana, contexts: {concentrating: 0.7, neutral: 0.2, relaxed: 0.1}}
        - {from: "10:00", to: "10:15", psl: sofa_1, contexts: {relaxed: 0.6, social: 0.4}}
        - {from: "10:15", to: "12:00", psl: desk_ana, contexts: {concentrating: 0.7, neutral: 0.2, relaxed: 0.1}}
        - {from: "13:00", to: "14:00", psl: desk_ana, contexts: {tired: 0.6, concentrating: 0.3, neutral: 0.1}}
        - {from: "14:00", to: "14:40", psl: meeting_a, contexts: {neutral: 0.7, concentrating: 0.3}}
        - {from: "14:40", to: "15:00", psl: meeting_a, contexts: {social: 0.8, relaxed: 0.2}}
        - {from: "15:00", to: "15:30", psl: desk_ana, contexts: {concentrating: 0.6, neutral: 0.2, tired: 0.2}}
        - {from: "15:30", to: "15:45", psl: sofa_1, contexts: {relaxed: 0.6, social: 0.4}}
        - {from: "15:45", to: "18:30", psl: desk_ana, contexts: {concentrating: 0.6, neutral: 0.2, tired: 0.2}}
      tue:
        - {from: "09:15", to: "10:00", psl: desk_ana, contexts: {concentrating: 0.7, neutral: 0.2, relaxed: 0.1}}
        - {from: "10:00", to: "10:15", psl: sofa_1, contexts: {relaxed: 0.6, social: 0.4}}
        - {from: "10:15", to: "12:00", psl: desk_ana, contexts: {concentrating: 0.7, neutral: 0.2, relaxed: 0.1}}
        - {from: "13:00", to: "14:30", psl: desk_ana, contexts: {tired: 0.6, concentrating: 0.3, neutral: 0.1}}
        - {from: "14:30", to: "15:30", psl: desk_ana, contexts: {concentrating: 0.6, neutral: 0.2, tired: 0.2}}
        - {from: "15:30", to: "15:45", psl: sofa_1, contexts: {relaxed: 0.6, social: 0.4}}
        - {from: "15:45", to: "18:30", psl: desk_ana, contexts: {concentrating: 0.6, neutral: 0.2, tired: 0.2}}
      wed:
        - {from: "09:15", to: "10:00", psl: desk_ana, contexts: {concentrating: 0.7, neutral: 0.2, relaxed: 0.1}}
        - {from: "10:00", to: "10:15", psl: sofa_1, contexts: {relaxed: 0.6, social: 0.4}}
        - {from: "10:15", to: "12:00", psl: desk_ana, contexts: {concentrating: 0.7, neutral: 0.2, relaxed: 0.1}}
        - {from: "13:00", to: "14:30", psl: desk_ana, contexts: {tired: 0.6, concentrating: 0.3, neutral: 0.1}}
        - {from: "14:30", to: "15:30", psl: desk_ana, contexts: {concentrating: 0.6, neutral: 0.2, tired: 0.2}}
        - {from: "15:30", to: "15:45", psl: sofa_1, contexts: {relaxed: 0.6, social: 0.4}}
        - {from: "15:45", to: "18:30", psl: desk_ana, contexts: {concentrating: 0.6, neutral: 0.2, tired: 0.2}}
      thu:
        - {from: "09:15", to: "10:00", psl: desk_ana, contexts: {concentrating: 0.7, neutral: 0.2, relaxed: 0.1}}
        - {from: "10:00", to: "10:15", psl: sofa_1, contexts: {relaxed: 0.6, social: 0.4}}
        - {from: "10:15", to: "12:00", psl: desk_ana, contexts: {concentrating: 0.7, neutral: 0.2, relaxed: 0.1}}
        - {from: "13:00", to: "14:30", psl: desk_ana, contexts: {tired: 0.6, concentrating: 0.3, neutral: 0.1}}
        - {from: "14:30", to: "15:30", psl: desk_ana, contexts: {concentrating: 0.6, neutral: 0.2, tired: 0.2}}
        - {from: "15:30", to: "15:45", psl: sofa_1, contexts: {relaxed: 0.6, social: 0.4}}
        - {from: "15:45", to: "18:30", psl: desk_ana, contexts: {concentrating: 0.6, neutral: 0.2, tired: 0.2}}
      fri:
        - {from: "09:15", to: "10:00", psl: desk_ana, contexts: {concentrating: 0.7, neutral: 0.2, relaxed: 0.1}}
        - {from: "10:00", to: "10:15", psl: sofa_1, contexts: {relaxed: 0.6, social: 0.4}}
        - {from: "10:15", to: "12:00", psl: desk_ana, contexts: {concentrating: 0.7, neutral: 0.2, relaxed: 0.1}}
        - {from: "13:00", to: "14:30", psl: desk_ana, contexts: {tired: 0.6, concentrating: 0.3, neutral: 0.1}}
        - {from: "14:30", to: "15:30", psl: desk_ana, contexts: {concentrating: 0.6, neutral: 0.2, tired: 0.2}}
        - {from: "15:30", to: "15:45", psl: sofa_1, contexts: {relaxed: 0.6, social: 0.4}}
        - {from: "15:45", to: "18:30", psl: desk_ana, contexts: {concentrating: 0.6, neutral: 0.2, tired: 0.2}}
      sat:
        - {from: "10:00", to: "13:00", psl: desk_ana, contexts: {concentrating: 0.8, neutral: 0.2}}
  - name: ben
    jitter_min: 15
    absent_day_probability: 0.05
    weekly:
      mon:
        - {from: "09:30", to: "10:15", psl: desk_ben, contexts: {concentrating: 0.7, neutral: 0.2, relaxed: 0.1}}
        - {from: "10:15", to: "10:30", psl: sofa_2, contexts: {relaxed: 0.6, social: 0.4}}
        - {from: "10:30", to: "12:00", psl: desk_ben, contexts: {concentrating: 0.7, neutral: 0.2, relaxed: 0.1}}
        - {from: "13:00", to: "14:00", psl: desk_ben, contexts: {tired: 0.6, concentrating: 0.3, neutral: 0.1}}
        - {from: "14:00", to: "14:40", psl: meeting_b, contexts: {neutral: 0.7, concentrating: 0.3}}
        - {from: "14:40", to: "15:00", psl: meeting_b, contexts: {social: 0.8, relaxed: 0.2}}
        - {from: "15:00", to: "15:40", psl: desk_ben, contexts: {concentrating: 0.6, neutral: 0.2, tired: 0.2}}
        - {from: "15:40", to: "15:55", psl: sofa_2, contexts: {relaxed: 0.6, social: 0.4}}
        - {from: "15:55", to: "18:30", psl: desk_ben, contexts: {concentrating: 0.6, neutral: 0.2, tired: 0.2}}
      tue:
        - {from: "09:30", to: "10:15", psl: desk_ben, contexts: {concentrating: 0.7, neutral: 0.2, relaxed: 0.1}}
        - {from: "10:15", to: "10:30", psl: sofa_2, contexts: {relaxed: 0.6, social: 0.4}}
        - {from: "10:30", to: "12:00", psl: desk_ben, contexts: {concentrating: 0.7, neutral: 0.2, relaxed: 0.1}}
        - {from: "13:00", to: "14:30", psl: desk_ben, contexts: {tired: 0.6, concentrating: 0.3, neutral: 0.1}}
        - {from: "14:30", to: "15:40", psl: desk_ben, contexts: {concentrating: 0.6, neutral: 0.2, tired: 0.2}}
        - {from: "15:40", to: "15:55", psl: sofa_2, contexts: {relaxed: 0.6, social: 0.4}}
        - {from: "15:55", to: "18:30", psl: desk_ben, contexts: {concentrating: 0.6, neutral: 0.2, tired: 0.2}}
      wed:
        - {from: "09:30", to: "10:15", psl: desk_ben, contexts: {concentrating: 0.7, neutral: 0.2, relaxed: 0.1}}
        - {from: "10:15", to: "10:30", psl: sofa_2, contexts: {relaxed: 0.6, social: 0.4}}
        - {from: "10:30", to: "12:00", psl: desk_ben, contexts: {concentrating: 0.7, neutral: 0.2, relaxed: 0.1}}
        - {from: "13:00", to: "14:30", psl: desk_ben, contexts: {tired: 0.6, concentrating: 0.3, neutral: 0.1}}
        - {from: "14:30", to: "15:40", psl: desk_ben, contexts: {concentrating: 0.6, neutral: 0.2, tired: 0.2}}
        - {from: "15:40", to: "15:55", psl: sofa_2, contexts: {relaxed: 0.6, social: 0.4}}
        - {from: "15:55", to: "18:30", psl: desk_ben, contexts: {concentrating: 0.6, neutral: 0.2, tired: 0.2}}
      thu:
        - {from: "09:30", to: "10:15", psl: desk_ben, contexts: {concentrating: 0.7, neutral: 0.2, relaxed: 0.1}}
        - {from: "10:15", to: "10:30", psl: sofa_2, contexts: {relaxed: 0.6, social: 0.4}}
        - {from: "10:30", to: "12:00", psl: desk_ben, contexts: {concentrating: 0.7, neutral: 0.2, relaxed: 0.1}}
        - {from: "13:00", to: "14:30", psl: desk_ben, contexts: {tired: 0.6, concentrating: 0.3, neutral: 0.1}}
        - {from: "14:30", to: "15:40", psl: desk_ben, contexts: {concentrating: 0.6, neutral: 0.2, tired: 0.2}}
        - {from: "15:40", to: "15:55", psl: sofa_2, contexts: {relaxed: 0.6, social: 0.4}}
        - {from: "15:55", to: "18:30", psl: desk_ben, contexts: {concentrating: 0.6, neutral: 0.2, tired: 0.2}}
      fri:
        - {from: "09:30", to: "10:15", psl: desk_ben, contexts: {concentrating: 0.7, neutral: 0.2, relaxed: 0.1}}
        - {from: "10:15", to: "10:30", psl: sofa_2, contexts: {relaxed: 0.6, social: 0.4}}
        - {from: "10:30", to: "12:00", psl: desk_ben, contexts: {concentrating: 0.7, neutral: 0.2, relaxed: 0.1}}
        - {from: "13:00", to: "14:30", psl: desk_ben, contexts: {tired: 0.6, concentrating: 0.3, neutral: 0.1}}
        - {from: "14:30", to: "15:40", psl: desk_ben, contexts: {concentrating: 0.6, neutral: 0.2, tired: 0.2}}
        - {from: "15:40", to: "15:55", psl: sofa_2, contexts: {relaxed: 0.6, social: 0.4}}
        - {from: "15:55", to: "18:30", psl: desk_ben, contexts: {concentrating: 0.6, neutral: 0.2, tired: 0.2}}
  - name: chloe
    jitter_min: 10
    absent_day_probability: 0.05
    weekly:
      mon:
        - {from: "09:15", to: "10:30", psl: desk_chloe, contexts: {concentrating: 0.7, neutral: 0.2, relaxed: 0.1}}
        - {from: "10:30", to: "10:45", psl: sofa_1, contexts: {relaxed: 0.6, social: 0.4}}
        - {from: "10:45", to: "12:00", psl: desk_chloe, contexts: {concentrating: 0.7, neutral: 0.2, relaxed: 0.1}}
        - {from: "13:00", to: "13:30", psl: sofa_2, contexts: {napping: 0.8, tired: 0.2}}
        - {from: "13:30", to: "14:00", psl: desk_chloe, contexts: {tired: 0.6, concentrating: 0.3, neutral: 0.1}}
        - {from: "14:00", to: "14:40", psl: meeting_c, contexts: {neutral: 0.7, concentrating: 0.3}}
        - {from: "14:40", to: "15:00", psl: meeting_c, contexts: {social: 0.8, relaxed: 0.2}}
        - {from: "15:00", to: "15:50", psl: desk_chloe, contexts: {concentrating: 0.6, neutral: 0.2, tired: 0.2}}
        - {from: "15:50", to: "16:05", psl: sofa_1, contexts: {relaxed: 0.6, social: 0.4}}
        - {from: "16:05", to: "17:45", psl: desk_chloe, contexts: {concentrating: 0.6, neutral: 0.2, tired: 0.2}}
      tue:
        - {from: "09:15", to: "10:30", psl: desk_chloe, contexts: {concentrating: 0.7, neutral: 0.2, relaxed: 0.1}}
        - {from: "10:30", to: "10:45", psl: sofa_1, contexts: {relaxed: 0.6, social: 0.4}}
        - {from: "10:45", to: "12:00", psl: desk_chloe, contexts: {concentrating: 0.7, neutral: 0.2, relaxed: 0.1}}
        - {from: "13:00", to: "13:30", psl: sofa_2, contexts: {napping: 0.8, tired: 0.2}}
        - {from: "13:30", to: "14:30", psl: desk_chloe, contexts: {tired: 0.6, concentrating: 0.3, neutral: 0.1}}
        - {from: "14:30", to: "15:50", psl: desk_chloe, contexts: {concentrating: 0.6, neutral: 0.2, tired: 0.2}}
        - {from: "15:50", to: "16:05", psl: sofa_1, contexts: {relaxed: 0.6, social: 0.4}}
        - {from: "16:05", to: "17:45", psl: desk_chloe, contexts: {concentrating: 0.6, neutral: 0.2, tired: 0.2}}
      wed:
        - {from: "09:15", to: "10:30", psl: desk_chloe, contexts: {concentrating: 0.7, neutral: 0.2, relaxed: 0.1}}
        - {from: "10:30", to: "10:45", psl: sofa_1, contexts: {relaxed: 0.6, social: 0.4}}
        - {from: "10:45", to: "12:00", psl: desk_chloe, contexts: {concentrating: 0.7, neutral: 0.2, relaxed: 0.1}}
        - {from: "13:00", to: "13:30", psl: sofa_2, contexts: {napping: 0.8, tired: 0.2}}
        - {from: "13:30", to: "14:30", psl: desk_chloe, contexts: {tired: 0.6, concentrating: 0.3, neutral: 0.1}}
        - {from: "14:30", to: "15:50", psl: desk_chloe, contexts: {concentrating: 0.6, neutral: 0.2, tired: 0.2}}
        - {from: "15:50", to: "16:05", psl: sofa_1, contexts: {relaxed: 0.6, social: 0.4}}
        - {from: "16:05", to: "17:45", psl: desk_chloe, contexts: {concentrating: 0.6, neutral: 0.2, tired: 0.2}}
      thu:
        - {from: "09:15", to: "10:30", psl: desk_chloe, contexts: {concentrating: 0.7, neutral: 0.2, relaxed: 0.1}}
        - {from: "10:30", to: "10:45", psl: sofa_1, contexts: {relaxed: 0.6, social: 0.4}}
        - {from: "10:45", to: "12:00", psl: desk_chloe, contexts: {concentrating: 0.7, neutral: 0.2, relaxed: 0.1}}
        - {from: "13:00", to: "13:30", psl: sofa_2, contexts: {napping: 0.8, tired: 0.2}}
        - {from: "13:30", to: "14:30", psl: desk_chloe, contexts: {tired: 0.6, concentrating: 0.3, neutral: 0.1}}
        - {from: "14:30", to: "15:50", psl: desk_chloe, contexts: {concentrating: 0.6, neutral: 0.2, tired: 0.2}}
        - {from: "15:50", to: "16:05", psl: sofa_1, contexts: {relaxed: 0.6, social: 0.4}}
        - {from: "16:05", to: "17:45", psl: desk_chloe, contexts: {concentrating: 0.6, neutral: 0.2, tired: 0.2}}
      fri:
        - {from: "09:15", to: "10:30", psl: desk_chloe, contexts: {concentrating: 0.7, neutral: 0.2, relaxed: 0.1}}
        - {from: "10:30", to: "10:45", psl: sofa_1, contexts: {relaxed: 0.6, social: 0.4}}
        - {from: "10:45", to: "12:00", psl: desk_chloe, contexts: {concentrating: 0.7, neutral: 0.2, relaxed: 0.1}}
        - {from: "13:00", to: "13:30", psl: sofa_2, contexts: {napping: 0.8, tired: 0.2}}
        - {from: "13:30", to: "14:30", psl: desk_chloe, contexts: {tired: 0.6, concentrating: 0.3, neutral: 0.1}}
        - {from: "14:30", to: "15:50", psl: desk_chloe, contexts: {concentrating: 0.6, neutral: 0.2, tired: 0.2}}
        - {from: "15:50", to: "16:05", psl: sofa_1, contexts: {relaxed: 0.6, social: 0.4}}
        - {from: "16:05", to: "17:45", psl: desk_chloe, contexts: {concentrating: 0.6, neutral: 0.2, tired: 0.2}}
  - name: dan
    jitter_min: 15
    absent_day_probability: 0.05
    weekly:
      mon:
        - {from: "09:30", to: "10:45", psl: desk_dan, contexts: {concentrating: 0.7, neutral: 0.2, relaxed: 0.1}}
        - {from: "10:45", to: "11:00", psl: sofa_2, contexts: {relaxed: 0.6, social: 0.4}}
        - {from: "11:00", to: "12:00", psl: desk_dan, contexts: {concentrating: 0.7, neutral: 0.2, relaxed: 0.1}}
        - {from: "13:00", to: "14:00", psl: desk_dan, contexts: {tired: 0.6, concentrating: 0.3, neutral: 0.1}}
        - {from: "14:00", to: "14:40", psl: meeting_d, contexts: {neutral: 0.7, concentrating: 0.3}}
        - {from: "14:40", to: "15:00", psl: meeting_d, contexts: {social: 0.8, relaxed: 0.2}}
        - {from: "15:00", to: "16:00", psl: desk_dan, contexts: {concentrating: 0.6, neutral: 0.2, tired: 0.2}}
        - {from: "16:00", to: "16:15", psl: sofa_2, contexts: {relaxed: 0.6, social: 0.4}}
        - {from: "16:15", to: "18:30", psl: desk_dan, contexts: {concentrating: 0.6, neutral: 0.2, tired: 0.2}}
      tue:
        - {from: "09:30", to: "10:45", psl: desk_dan, contexts: {concentrating: 0.7, neutral: 0.2, relaxed: 0.1}}
        - {from: "10:45", to: "11:00", psl: sofa_2, contexts: {relaxed: 0.6, social: 0.4}}
        - {from: "11:00", to: "12:00", psl: desk_dan, contexts: {concentrating: 0.7, neutral: 0.2, relaxed: 0.1}}
        - {from: "13:00", to: "14:30", psl: desk_dan, contexts: {tired: 0.6, concentrating: 0.3, neutral: 0.1}}
        - {from: "14:30", to: "16:00", psl: desk_dan, contexts: {concentrating: 0.6, neutral: 0.2, tired: 0.2}}
        - {from: "16:00", to: "16:15", psl: sofa_2, contexts: {relaxed: 0.6, social: 0.4}}
        - {from: "16:15", to: "18:30", psl: desk_dan, contexts: {concentrating: 0.6, neutral: 0.2, tired: 0.2}}
      wed:
        - {from: "09:30", to: "10:45", psl: desk_dan, contexts: {concentrating: 0.7, neutral: 0.2, relaxed: 0.1}}
        - {from: "10:45", to: "11:00", psl: sofa_2, contexts: {relaxed: 0.6, social: 0.4}}
        - {from: "11:00", to: "12:00", psl: desk_dan, contexts: {concentrating: 0.7, neutral: 0.2, relaxed: 0.1}}
        - {from: "13:00", to: "14:30", psl: desk_dan, contexts: {tired: 0.6, concentrating: 0.3, neutral: 0.1}}
        - {from: "14:30", to: "16:00", psl: desk_dan, contexts: {concentrating: 0.6, neutral: 0.2, tired: 0.2}}
        - {from: "16:00", to: "16:15", psl: sofa_2, contexts: {relaxed: 0.6, social: 0.4}}
        - {from: "16:15", to: "18:30", psl: desk_dan, contexts: {concentrating: 0.6, neutral: 0.2, tired: 0.2}}
      thu:
        - {from: "09:30", to: "10:45", psl: desk_dan, contexts: {concentrating: 0.7, neutral: 0.2, relaxed: 0.1}}
        - {from: "10:45", to: "11:00", psl: sofa_2, contexts: {relaxed: 0.6, social: 0.4}}
        - {from: "11:00", to: "12:00", psl: desk_dan, contexts: {concentrating: 0.7, neutral: 0.2, relaxed: 0.1}}
        - {from: "13:00", to: "14:30", psl: desk_dan, contexts: {tired: 0.6, concentrating: 0.3, neutral: 0.1}}
        - {from: "14:30", to: "16:00", psl: desk_dan, contexts: {concentrating: 0.6, neutral: 0.2, tired: 0.2}}
        - {from: "16:00", to: "16:15", psl: sofa_2, contexts: {relaxed: 0.6, social: 0.4}}
        - {from: "16:15", to: "18:30", psl: desk_dan, contexts: {concentrating: 0.6, neutral: 0.2, tired: 0.2}}
      fri:
        - {from: "09:30", to: "10:45", psl: desk_dan, contexts: {concentrating: 0.7, neutral: 0.2, relaxed: 0.1}}
        - {from: "10:45", to: "11:00", psl: sofa_2, contexts: {relaxed: 0.6, social: 0.4}}
        - {from: "11:00", to: "12:00", psl: desk_dan, contexts: {concentrating: 0.7, neutral: 0.2, relaxed: 0.1}}
        - {from: "13:00", to: "14:30", psl: desk_dan, contexts: {tired: 0.6, concentrating: 0.3, neutral: 0.1}}
        - {from: "14:30", to: "16:00", psl: desk_dan, contexts: {concentrating: 0.6, neutral: 0.2, tired: 0.2}}
        - {from: "16:00", to: "16:15", psl: sofa_2, contexts: {relaxed: 0.6, social: 0.4}}
        - {from: "16:15", to: "18:30", psl: desk_dan, contexts: {concentrating: 0.6, neutral: 0.2, tired: 0.2}}
  - name: eva
    jitter_min: 10
    absent_day_probability: 0.05
    weekly:
      mon:
        - {from: "09:30", to: "11:00", psl: desk_eva, contexts: {concentrating: 0.7, neutral: 0.2, relaxed: 0.1}}
        - {from: "11:00", to: "11:15", psl: sofa_1, contexts: {relaxed: 0.6, social: 0.4}}
        - {from: "11:15", to: "12:00", psl: desk_eva, contexts: {concentrating: 0.7, neutral: 0.2, relaxed: 0.1}}
        - {from: "13:00", to: "14:30", psl: desk_eva, contexts: {tired: 0.6, concentrating: 0.3, neutral: 0.1}}
        - {from: "14:30", to: "15:30", psl: desk_eva, contexts: {concentrating: 0.6, neutral: 0.2, tired: 0.2}}
        - {from: "15:30", to: "15:45", psl: sofa_1, contexts: {relaxed: 0.6, social: 0.4}}
        - {from: "15:45", to: "17:15", psl: desk_eva, contexts: {concentrating: 0.6, neutral: 0.2, tired: 0.2}}
      tue:
        - {from: "09:30", to: "11:00", psl: desk_eva, contexts: {concentrating: 0.7, neutral: 0.2, relaxed: 0.1}}
        - {from: "11:00", to: "11:15", psl: sofa_1, contexts: {relaxed: 0.6, social: 0.4}}
        - {from: "11:15", to: "12:00", psl: desk_eva, contexts: {concentrating: 0.7, neutral: 0.2, relaxed: 0.1}}
        - {from: "13:00", to: "14:30", psl: desk_eva, contexts: {tired: 0.6, concentrating: 0.3, neutral: 0.1}}
        - {from: "14:30", to: "15:30", psl: desk_eva, contexts: {concentrating: 0.6, neutral: 0.2, tired: 0.2}}
        - {from: "15:30", to: "15:45", psl: sofa_1, contexts: {relaxed: 0.6, social: 0.4}}
        - {from: "15:45", to: "17:15", psl: desk_eva, contexts: {concentrating: 0.6, neutral: 0.2, tired: 0.2}}
      wed:
        - {from: "09:30", to: "10:00", psl: desk_eva, contexts: {concentrating: 0.7, neutral: 0.2, relaxed: 0.1}}
        - {from: "10:00", to: "10:40", psl: meeting_a, contexts: {neutral: 0.7, concentrating: 0.3}}
        - {from: "10:40", to: "11:00", psl: meeting_a, contexts: {social: 0.8, relaxed: 0.2}}
        - {from: "11:00", to: "11:15", psl: sofa_1, contexts: {relaxed: 0.6, social: 0.4}}
        - {from: "11:15", to: "12:00", psl: desk_eva, contexts: {concentrating: 0.7, neutral: 0.2, relaxed: 0.1}}
        - {from: "13:00", to: "14:30", psl: desk_eva, contexts: {tired: 0.6, concentrating: 0.3, neutral: 0.1}}
        - {from: "14:30", to: "15:30", psl: desk_eva, contexts: {concentrating: 0.6, neutral: 0.2, tired: 0.2}}
        - {from: "15:30", to: "15:45", psl: sofa_1, contexts: {relaxed: 0.6, social: 0.4}}
        - {from: "15:45", to: "17:15", psl: desk_eva, contexts: {concentrating: 0.6, neutral: 0.2, tired: 0.2}}
      thu:
        - {from: "09:30", to: "11:00", psl: desk_eva, contexts: {concentrating: 0.7, neutral: 0.2, relaxed: 0.1}}
        - {from: "11:00", to: "11:15", psl: sofa_1, contexts: {relaxed: 0.6, social: 0.4}}
        - {from: "11:15", to: "12:00", psl: desk_eva, contexts: {concentrating: 0.7, neutral: 0.2, relaxed: 0.1}}
        - {from: "13:00", to: "14:30", psl: desk_eva, contexts: {tired: 0.6, concentrating: 0.3, neutral: 0.1}}
        - {from: "14:30", to: "15:30", psl: desk_eva, contexts: {concentrating: 0.6, neutral: 0.2, tired: 0.2}}
        - {from: "15:30", to: "15:45", psl: sofa_1, contexts: {relaxed: 0.6, social: 0.4}}
        - {from: "15:45", to: "17:15", psl: desk_eva, contexts: {concentrating: 0.6, neutral: 0.2, tired: 0.2}}
      fri:
        - {from: "09:30", to: "11:00", psl: desk_eva, contexts: {concentrating: 0.7, neutral: 0.2, relaxed: 0.1}}
        - {from: "11:00", to: "11:15", psl: sofa_1, contexts: {relaxed: 0.6, social: 0.4}}
        - {from: "11:15", to: "12:00", psl: desk_eva, contexts: {concentrating: 0.7, neutral: 0.2, relaxed: 0.1}}
        - {from: "13:00", to: "14:30", psl: desk_eva, contexts: {tired: 0.6, concentrating: 0.3, neutral: 0.1}}
        - {from: "14:30", to: "15:30", psl: desk_eva, contexts: {concentrating: 0.6, neutral: 0.2, tired: 0.2}}
        - {from: "15:30", to: "15:45", psl: sofa_1, contexts: {relaxed: 0.6, social: 0.4}}
        - {from: "15:45", to: "17:15", psl: desk_eva, contexts: {concentrating: 0.6, neutral: 0.2, tired: 0.2}}
  - name: femi
    jitter_min: 15
    absent_day_probability: 0.05
    weekly:
      mon:
        - {from: "08:45", to: "10:00", psl: desk_femi, contexts: {concentrating: 0.7, neutral: 0.2, relaxed: 0.1}}
        - {from: "10:00", to: "10:15", psl: sofa_2, contexts: {relaxed: 0.6, social: 0.4}}
        - {from: "10:15", to: "12:00", psl: desk_femi, contexts: {concentrating: 0.7, neutral: 0.2, relaxed: 0.1}}
        - {from: "13:00", to: "14:30", psl: desk_femi, contexts: {tired: 0.6, concentrating: 0.3, neutral: 0.1}}
        - {from: "14:30", to: "15:40", psl: desk_femi, contexts: {concentrating: 0.6, neutral: 0.2, tired: 0.2}}
        - {from: "15:40", to: "15:55", psl: sofa_2, contexts: {relaxed: 0.6, social: 0.4}}
        - {from: "15:55", to: "18:30", psl: desk_femi, contexts: {concentrating: 0.6, neutral: 0.2, tired: 0.2}}
      tue:
        - {from: "08:45", to: "10:00", psl: desk_femi, contexts: {concentrating: 0.7, neutral: 0.2, relaxed: 0.1}}
        - {from: "10:00", to: "10:15", psl: sofa_2, contexts: {relaxed: 0.6, social: 0.4}}
        - {from: "10:15", to: "12:00", psl: desk_femi, contexts: {concentrating: 0.7, neutral: 0.2, relaxed: 0.1}}
        - {from: "13:00", to: "14:30", psl: desk_femi, contexts: {tired: 0.6, concentrating: 0.3, neutral: 0.1}}
        - {from: "14:30", to: "15:40", psl: desk_femi, contexts: {concentrating: 0.6, neutral: 0.2, tired: 0.2}}
        - {from: "15:40", to: "15:55", psl: sofa_2, contexts: {relaxed: 0.6, social: 0.4}}
        - {from: "15:55", to: "18:30", psl: desk_femi, contexts: {concentrating: 0.6, neutral: 0.2, tired: 0.2}}
      wed:
        - {from: "08:45", to: "10:00", psl: desk_femi, contexts: {concentrating: 0.7, neutral: 0.2, relaxed: 0.1}}
        - {from: "10:00", to: "10:40", psl: meeting_b, contexts: {neutral: 0.7, concentrating: 0.3}}
        - {from: "10:40", to: "11:00", psl: meeting_b, contexts: {social: 0.8, relaxed: 0.2}}
        - {from: "11:00", to: "12:00", psl: desk_femi, contexts: {concentrating: 0.7, neutral: 0.2, relaxed: 0.1}}
        - {from: "13:00", to: "14:30", psl: desk_femi, contexts: {tired: 0.6, concentrating: 0.3, neutral: 0.1}}
        - {from: "14:30", to: "15:40", psl: desk_femi, contexts: {concentrating: 0.6, neutral: 0.2, tired: 0.2}}
        - {from: "15:40", to: "15:55", psl: sofa_2, contexts: {relaxed: 0.6, social: 0.4}}
        - {from: "15:55", to: "18:30", psl: desk_femi, contexts: {concentrating: 0.6, neutral: 0.2, tired: 0.2}}
      thu:
        - {from: "08:45", to: "10:00", psl: desk_femi, contexts: {concentrating: 0.7, neutral: 0.2, relaxed: 0.1}}
        - {from: "10:00", to: "10:15", psl: sofa_2, contexts: {relaxed: 0.6, social: 0.4}}
        - {from: "10:15", to: "12:00", psl: desk_femi, contexts: {concentrating: 0.7, neutral: 0.2, relaxed: 0.1}}
        - {from: "13:00", to: "14:30", psl: desk_femi, contexts: {tired: 0.6, concentrating: 0.3, neutral: 0.1}}
        - {from: "14:30", to: "15:40", psl: desk_femi, contexts: {concentrating: 0.6, neutral: 0.2, tired: 0.2}}
        - {from: "15:40", to: "15:55", psl: sofa_2, contexts: {relaxed: 0.6, social: 0.4}}
        - {from: "15:55", to: "18:30", psl: desk_femi, contexts: {concentrating: 0.6, neutral: 0.2, tired: 0.2}}
      fri:
        - {from: "08:45", to: "10:00", psl: desk_femi, contexts: {concentrating: 0.7, neutral: 0.2, relaxed: 0.1}}
        - {from: "10:00", to: "10:15", psl: sofa_2, contexts: {relaxed: 0.6, social: 0.4}}
        - {from: "10:15", to: "12:00", psl: desk_femi, contexts: {concentrating: 0.7, neutral: 0.2, relaxed: 0.1}}
        - {from: "13:00", to: "14:30", psl: desk_femi, contexts: {tired: 0.6, concentrating: 0.3, neutral: 0.1}}
        - {from: "14:30", to: "15:40", psl: desk_femi, contexts: {concentrating: 0.6, neutral: 0.2, tired: 0.2}}
        - {from: "15:40", to: "15:55", psl: sofa_2, contexts: {relaxed: 0.6, social: 0.4}}
        - {from: "15:55", to: "18:30", psl: desk_femi, contexts: {concentrating: 0.6, neutral: 0.2, tired: 0.2}}
  - name: gus
    jitter_min: 10
    absent_day_probability: 0.05
    weekly:
      mon:
        - {from: "09:30", to: "10:15", psl: desk_gus, contexts: {concentrating: 0.7, neutral: 0.2, relaxed: 0.1}}
        - {from: "10:15", to: "10:30", psl: sofa_1, contexts: {relaxed: 0.6, social: 0.4}}
        - {from: "10:30", to: "12:00", psl: desk_gus, contexts: {concentrating: 0.7, neutral: 0.2, relaxed: 0.1}}
        - {from: "13:00", to: "14:30", psl: desk_gus, contexts: {tired: 0.6, concentrating: 0.3, neutral: 0.1}}
        - {from: "14:30", to: "15:50", psl: desk_gus, contexts: {concentrating: 0.6, neutral: 0.2, tired: 0.2}}
        - {from: "15:50", to: "16:05", psl: sofa_1, contexts: {relaxed: 0.6, social: 0.4}}
        - {from: "16:05", to: "17:45", psl: desk_gus, contexts: {concentrating: 0.6, neutral: 0.2, tired: 0.2}}
      tue:
        - {from: "09:30", to: "10:15", psl: desk_gus, contexts: {concentrating: 0.7, neutral: 0.2, relaxed: 0.1}}
        - {from: "10:15", to: "10:30", psl: sofa_1, contexts: {relaxed: 0.6, social: 0.4}}
        - {from: "10:30", to: "12:00", psl: desk_gus, contexts: {concentrating: 0.7, neutral: 0.2, relaxed: 0.1}}
        - {from: "13:00", to: "14:30", psl: desk_gus, contexts: {tired: 0.6, concentrating: 0.3, neutral: 0.1}}
        - {from: "14:30", to: "15:50", psl: desk_gus, contexts: {concentrating: 0.6, neutral: 0.2, tired: 0.2}}
        - {from: "15:50", to: "16:05", psl: sofa_1, contexts: {relaxed: 0.6, social: 0.4}}
        - {from: "16:05", to: "17:45", psl: desk_gus, contexts: {concentrating: 0.6, neutral: 0.2, tired: 0.2}}
      wed:
        - {from: "09:30", to: "10:00", psl: desk_gus, contexts: {concentrating: 0.7, neutral: 0.2, relaxed: 0.1}}
        - {from: "10:00", to: "10:40", psl: meeting_c, contexts: {neutral: 0.7, concentrating: 0.3}}
        - {from: "10:40", to: "11:00", psl: meeting_c, contexts: {social: 0.8, relaxed: 0.2}}
        - {from: "11:00", to: "12:00", psl: desk_gus, contexts: {concentrating: 0.7, neutral: 0.2, relaxed: 0.1}}
        - {from: "13:00", to: "14:30", psl: desk_gus, contexts: {tired: 0.6, concentrating: 0.3, neutral: 0.1}}
        - {from: "14:30", to: "15:50", psl: desk_gus, contexts: {concentrating: 0.6, neutral: 0.2, tired: 0.2}}
        - {from: "15:50", to: "16:05", psl: sofa_1, contexts: {relaxed: 0.6, social: 0.4}}
        - {from: "16:05", to: "17:45", psl: desk_gus, contexts: {concentrating: 0.6, neutral: 0.2, tired: 0.2}}
      thu:
        - {from: "09:30", to: "10:15", psl: desk_gus, contexts: {concentrating: 0.7, neutral: 0.2, relaxed: 0.1}}
        - {from: "10:15", to: "10:30", psl: sofa_1, contexts: {relaxed: 0.6, social: 0.4}}
        - {from: "10:30", to: "12:00", psl: desk_gus, contexts: {concentrating: 0.7, neutral: 0.2, relaxed: 0.1}}
        - {from: "13:00", to: "14:30", psl: desk_gus, contexts: {tired: 0.6, concentrating: 0.3, neutral: 0.1}}
        - {from: "14:30", to: "15:50", psl: desk_gus, contexts: {concentrating: 0.6, neutral: 0.2, tired: 0.2}}
        - {from: "15:50", to: "16:05", psl: sofa_1, contexts: {relaxed: 0.6, social: 0.4}}
        - {from: "16:05", to: "17:45", psl: desk_gus, contexts: {concentrating: 0.6, neutral: 0.2, tired: 0.2}}
      fri:
        - {from: "09:30", to: "10:15", psl: desk_gus, contexts: {concentrating: 0.7, neutral: 0.2, relaxed: 0.1}}
        - {from: "10:15", to: "10:30", psl: sofa_1, contexts: {relaxed: 0.6, social: 0.4}}
        - {from: "10:30", to: "12:00", psl: desk_gus, contexts: {concentrating: 0.7, neutral: 0.2, relaxed: 0.1}}
        - {from: "13:00", to: "14:30", psl: desk_gus, contexts: {tired: 0.6, concentrating: 0.3, neutral: 0.1}}
        - {from: "14:30", to: "15:50", psl: desk_gus, contexts: {concentrating: 0.6, neutral: 0.2, tired: 0.2}}
        - {from: "15:50", to: "16:05", psl: sofa_1, contexts: {relaxed: 0.6, social: 0.4}}
        - {from: "16:05", to: "17:45", psl: desk_gus, contexts: {concentrating: 0.6, neutral: 0.2, tired: 0.2}}
  - name: hana
    jitter_min: 15
    absent_day_probability: 0.05
    weekly:
      mon:
        - {from: "09:30", to: "10:30", psl: desk_hana, contexts: {concentrating: 0.7, neutral: 0.2, relaxed: 0.1}}
        - {from: "10:30", to: "10:45", psl: sofa_2, contexts: {relaxed: 0.6, social: 0.4}}
        - {from: "10:45", to: "12:00", psl: desk_hana, contexts: {concentrating: 0.7, neutral: 0.2, relaxed: 0.1}}
        - {from: "13:00", to: "14:30", psl: desk_hana, contexts: {tired: 0.6, concentrating: 0.3, neutral: 0.1}}
        - {from: "14:30", to: "16:00", psl: desk_hana, contexts: {concentrating: 0.6, neutral: 0.2, tired: 0.2}}
        - {from: "16:00", to: "16:15", psl: sofa_2, contexts: {relaxed: 0.6, social: 0.4}}
        - {from: "16:15", to: "18:30", psl: desk_hana, contexts: {concentrating: 0.6, neutral: 0.2, tired: 0.2}}
      tue:
        - {from: "09:30", to: "10:30", psl: desk_hana, contexts: {concentrating: 0.7, neutral: 0.2, relaxed: 0.1}}
        - {from: "10:30", to: "10:45", psl: sofa_2, contexts: {relaxed: 0.6, social: 0.4}}
        - {from: "10:45", to: "12:00", psl: desk_hana, contexts: {concentrating: 0.7, neutral: 0.2, relaxed: 0.1}}
        - {from: "13:00", to: "14:30", psl: desk_hana, contexts: {tired: 0.6, concentrating: 0.3, neutral: 0.1}}
        - {from: "14:30", to: "16:00", psl: desk_hana, contexts: {concentrating: 0.6, neutral: 0.2, tired: 0.2}}
        - {from: "16:00", to: "16:15", psl: sofa_2, contexts: {relaxed: 0.6, social: 0.4}}
        - {from: "16:15", to: "18:30", psl: desk_hana, contexts: {concentrating: 0.6, neutral: 0.2, tired: 0.2}}
      wed:
        - {from: "09:30", to: "10:00", psl: desk_hana, contexts: {concentrating: 0.7, neutral: 0.2, relaxed: 0.1}}
        - {from: "10:00", to: "10:40", psl: meeting_d, contexts: {neutral: 0.7, concentrating: 0.3}}
        - {from: "10:40", to: "11:00", psl: meeting_d, contexts: {social: 0.8, relaxed: 0.2}}
        - {from: "11:00", to: "12:00", psl: desk_hana, contexts: {concentrating: 0.7, neutral: 0.2, relaxed: 0.1}}
        - {from: "13:00", to: "14:30", psl: desk_hana, contexts: {tired: 0.6, concentrating: 0.3, neutral: 0.1}}
        - {from: "14:30", to: "16:00", psl: desk_hana, contexts: {concentrating: 0.6, neutral: 0.2, tired: 0.2}}
        - {from: "16:00", to: "16:15", psl: sofa_2, contexts: {relaxed: 0.6, social: 0.4}}
        - {from: "16:15", to: "18:30", psl: desk_hana, contexts: {concentrating: 0.6, neutral: 0.2, tired: 0.2}}
      thu:
        - {from: "09:30", to: "10:30", psl: desk_hana, contexts: {concentrating: 0.7, neutral: 0.2, relaxed: 0.1}}
        - {from: "10:30", to: "10:45", psl: sofa_2, contexts: {relaxed: 0.6, social: 0.4}}
        - {from: "10:45", to: "12:00", psl: desk_hana, contexts: {concentrating: 0.7, neutral: 0.2, relaxed: 0.1}}
        - {from: "13:00", to: "14:30", psl: desk_hana, contexts: {tired: 0.6, concentrating: 0.3, neutral: 0.1}}
        - {from: "14:30", to: "16:00", psl: desk_hana, contexts: {concentrating: 0.6, neutral: 0.2, tired: 0.2}}
        - {from: "16:00", to: "16:15", psl: sofa_2, contexts: {relaxed: 0.6, social: 0.4}}
        - {from: "16:15", to: "18:30", psl: desk_hana, contexts: {concentrating: 0.6, neutral: 0.2, tired: 0.2}}
      fri:
        - {from: "09:30", to: "10:30", psl: desk_hana, contexts: {concentrating: 0.7, neutral: 0.2, relaxed: 0.1}}
        - {from: "10:30", to: "10:45", psl: sofa_2, contexts: {relaxed: 0.6, social: 0.4}}
        - {from: "10:45", to: "12:00", psl: desk_hana, contexts: {concentrating: 0.7, neutral: 0.2, relaxed: 0.1}}
        - {from: "13:00", to: "14:30", psl: desk_hana, contexts: {tired: 0.6, concentrating: 0.3, neutral: 0.1}}
        - {from: "14:30", to: "16:00", psl: desk_hana, contexts: {concentrating: 0.6, neutral: 0.2, tired: 0.2}}
        - {from: "16:00", to: "16:15", psl: sofa_2, contexts: {relaxed: 0.6, social: 0.4}}
        - {from: "16:15", to: "18:30", psl: desk_hana, contexts: {concentrating: 0.6, neutral: 0.2, tired: 0.2}}
calls: []
call_rate_per_hour: 0.5
robot:
  start: [12.00, 7.00, 0.0000]
  speed_m_s: 0.6
  radius_m: 0.25
  fov_rad: 1.2
  range_m: 6.0
  # The camera also observes while the robot drives, every 2 s (1.2 m at 0.6 m/s), not only at
  # the 60 s ticks; see configs/simulate-large-office.yaml for what it is worth.
  sense_interval_s: 2
  sensing: {diagonal: 0.8}
