# Talos (1 s steps): stand 1 s, walk forward 2 s (0.146 m/s), turn 90 degrees to the left while
# walking on (6 steps of 0.262 rad), stop.
#   qpgait simulate --online scenarios/talos_walk.yaml --commands examples/online/talos_walk_turn_stop.yaml
# A command acts on the next step that starts once the walker's plan (180 ms ahead of its output in
# knots mode) reaches it: issued at 2.7 s, the step of 3.0 s turns.
events:
  - {t: 0.0, start: true, vx: 0.146}
  - {t: 2.7, vx: 0.1, yaw_rate: 0.2618}
  - {t: 8.7, stop: true}
