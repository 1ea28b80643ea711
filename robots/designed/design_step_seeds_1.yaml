# Designed by the design study design_step_seeds (design_step_seeds.yaml), design 1.
# Result: largest step height with Wilson lower bound >= 0.65 (rescue off): 0 mm; largest step height with Wilson lower bound >= 0.65 (rescue reactive): 0 mm; largest step height with Wilson lower bound >= 0.65 (rescue predictive): 0 mm; sweep trials passed 0/192; upper wheel's wall press 3.8453 N.
# Every value below is source designed: chosen by the study, not the paper's; the rest is the base robot's.
# Replay: build/benches/design_study benches/studies/design_step_seeds.yaml --out DIR  (its designs.csv row 1; the trials' resolved scenarios,
# with this robot inline, are initial/trials/000192.yaml and the following files there; `inpipe run FILE` runs one).
base: "../smartcrawler.yaml"
name: "design_step_seeds_1"
arm:
  length: {value: 90, unit: "mm", source: designed, note: "design study design_step_seeds, design 1"}
  modules:
    - {name: "12in", pivot_radius: {value: 55, unit: "mm", source: assumed, note: "for 12 in pipes"}}
    - {name: "14in", pivot_radius: {value: 80, unit: "mm", source: designed, note: "design study design_step_seeds, design 1"}}
    - {name: "16in", pivot_radius: {value: 105, unit: "mm", source: assumed, note: "for 16 in pipes"}}
    - {name: "18in", pivot_radius: {value: 130, unit: "mm", source: assumed, note: "for 18 in pipes"}}
    - {name: "20in", pivot_radius: {value: 155, unit: "mm", source: assumed, note: "for 20 in pipes"}}
    - {name: "22in", pivot_radius: {value: 180, unit: "mm", source: assumed, note: "for 22 in pipes"}}
spring:
  stiffness: {value: 4, unit: "N/mm", source: designed, note: "design study design_step_seeds, design 1"}
  a: {value: 90, unit: "mm", source: designed, note: "design study design_step_seeds, design 1"}
  theta_max: {value: 67.5, unit: "deg", source: designed, note: "design study design_step_seeds, design 1"}
wheel:
  radius: {value: 58, unit: "mm", source: designed, note: "design study design_step_seeds, design 1"}
  friction: {value: 0.7, unit: "1", source: designed, note: "design study design_step_seeds, design 1"}
