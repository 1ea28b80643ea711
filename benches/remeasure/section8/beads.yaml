# Section 8's weld beads at the repository's defaults: three rings of 1, 2, 3 and 5 mm (the
# catalog's obstacles_weld_beads), upright at 0.2 m/s against the fitted flow; the same rolled
# 60 deg; and at a wheel-wall friction of 0.8 (pipe.wall_friction 0.8 / 0.6: the contact's
# coefficient is the wheel's 0.6 times the wall's). Seeds 1-4. Run by benches/remeasure/explore8.sh.
kind: scenario_set
name: s8_beads
scenarios:
  - weld_beads_1mm.yaml
  - weld_beads_2mm.yaml
  - weld_beads_3mm.yaml
  - ../../scenarios/obstacles_weld_beads.yaml
seeds: {first: 1, last: 4}
variants:
  stance:
    upright: {start.roll_deg: 0}
    rolled60: {start.roll_deg: 60}
    friction08: {start.roll_deg: 0, pipe.wall_friction: 1.3333333}
