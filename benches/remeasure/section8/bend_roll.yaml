# Section 8's roll picked up in the catalog bends (the files as they are: roll 0 at the start, the
# phase machine, rescue off), at the repository's defaults; explore8.sh replays each trial and reads
# the roll at the run's end from its trajectory. Seeds 1-4.
kind: scenario_set
name: s8_bend_roll
scenarios:
  - ../../scenarios/bend_90_1p5D_14in.yaml
  - ../../scenarios/bend_45_3D_14in.yaml
  - ../../scenarios/bend_90_1p5D_18in.yaml
seeds: {first: 1, last: 4}
