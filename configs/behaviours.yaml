# hsm service behaviours (planning/behaviour_table.h): thesis §3.4, Table 3-2, and the delivery
# tasks of the §4.3 scenario. Every key with its default (BehaviourTable::Thesis()); unknown keys
# and contexts are errors.
behaviours:
  labels: [concentrating, tired, relaxed, napping, social, neutral]  # the contexts E, in order
  # Utility of a disturbance: a message handed over where the context's interruption rule does
  # not let its priority through, or a task with U(T, E) = 0 done for a person whose context
  # does not let a normal message through (concentrating, tired, napping). <= 0.
  disturbance_penalty: -10.0
  # Table 3-2, volume and interruption: volume low | medium | high of the robot's speaker;
  # interrupt = the lowest message priority that may interrupt (normal = "Yes", important =
  # "Important message only", emergent = "Emergent message only").
  contexts:
    concentrating: {volume: low, interrupt: important}
    tired: {volume: low, interrupt: important}
    relaxed: {volume: medium, interrupt: normal}
    napping: {volume: low, interrupt: emergent}
    social: {volume: high, interrupt: normal}
    neutral: {volume: medium, interrupt: normal}
  # Tasks as finite state machines of motion primitives (eq. 2.20): [go to `source`, `prepare`
  # steps] unless the robot already carries `item`, then go to the person and the `serve` steps.
  #   utility:         U(T, E) per context (Table 3-2; 0 where absent)
  #   message_utility: > 0 makes a message task: this utility wherever the context's rule lets
  #                    the instance's priority through, the disturbance penalty elsewhere
  #   item:            what the task hands over ("" none)
  #   source:          where the item comes from: a node name, "pickup" (the instance's pickup
  #                    node, e.g. the sender) or "" (none)
  #   prepare / serve: [{action, duration_s (seconds, >= 0)}]
  tasks:
    serve_coffee:
      utility: {concentrating: 8, tired: 8}
      message_utility: 0
      item: coffee
      source: kitchen
      prepare: [{action: fetch_cup, duration_s: 10}, {action: fill_coffee, duration_s: 20}]
      serve: [{action: hand_over, duration_s: 10}]
    serve_snacks:
      utility: {social: 8}
      message_utility: 0
      item: snack
      source: kitchen
      prepare: [{action: fetch_snack, duration_s: 10}]
      serve: [{action: hand_over, duration_s: 10}]
    book_massage:
      utility: {tired: 7}
      message_utility: 0
      item: ""
      source: ""
      prepare: []
      serve: [{action: book_massage, duration_s: 30}]
    play_music:
      utility: {tired: 6, relaxed: 8}
      message_utility: 0
      item: ""
      source: ""
      prepare: []
      serve: [{action: play_music, duration_s: 10}]
    turn_off_lights:
      utility: {napping: 8}
      message_utility: 0
      item: ""
      source: ""
      prepare: []
      serve: [{action: turn_off_lights, duration_s: 5}]
    report_news:
      utility: {social: 7}
      message_utility: 0
      item: ""
      source: ""
      prepare: []
      serve: [{action: report_news, duration_s: 60}]
    shake_hands:
      utility: {social: 6}
      message_utility: 0
      item: ""
      source: ""
      prepare: []
      serve: [{action: shake_hands, duration_s: 10}]
    greeting:
      utility: {neutral: 3}
      message_utility: 0
      item: ""
      source: ""
      prepare: []
      serve: [{action: greeting, duration_s: 5}]
    deliver_document:            # §4.3: picked up at the sender, handed to the receiver
      utility: {}
      message_utility: 6
      item: document
      source: pickup
      prepare: [{action: pick_up, duration_s: 10}]
      serve: [{action: hand_over, duration_s: 10}]
    deliver_message:             # spoken to the receiver
      utility: {}
      message_utility: 6
      item: ""
      source: ""
      prepare: []
      serve: [{action: speak_message, duration_s: 15}]
# Planner options (planning/planner.h, PlannerOptions), every key with its default.
planner:
  allow_wait: true                # `wait` (idle wait_s, utility 0) is a move of the search
  wait_s: 0.0                     # seconds of one wait; 0: the forecast step
  max_consecutive_per_person: 2   # tasks in a row for one person (§4.3); 0: no limit
  requested_only: false           # passive mode (§4.3 MPS): serve requested instances only
  request_bonus: 0.0              # utility added to a requested instance's EU, >= 0
  discount_per_hour: 0.1          # utility lost per hour of delay, [0, 1): serve sooner on ties
  volume_threshold: 0.2           # lowest volume among contexts at least this likely, (0, 1]
  interrupt_threshold: 0.5        # may interrupt when P(rule allows the priority) >= this
  dfs_max_sequences: 50000000     # DFS refuses when moves^horizon exceeds this
  node_limit: 20000000            # branch and bound gives up (optimal: false) after these nodes
  use_memo: true                  # branch and bound transposition table
  memo_max_entries: 4194304       # entries before the table stops growing
