# Designed by the design study design_step_seeds (design_step_seeds.yaml), design 4.
# Result: largest step height with Wilson lower bound >= 0.65 (rescue off): 3 mm; largest step height with Wilson lower bound >= 0.65 (rescue reactive): 1 mm; largest step height with Wilson lower bound >= 0.65 (rescue predictive): 2 mm; sweep trials passed 69/192; upper wheel's wall press 4.9061 N.
# Every value below is source designed: chosen by the study, not the paper's; the rest is the base robot's.
# Replay: build/benches/design_study benches/studies/design_step_seeds.yaml --out DIR  (its designs.csv row 4; the trials' resolved scenarios,
# with this robot inline, are initial/trials/000768.yaml and the following files there; `inpipe run FILE` runs one).
base: "../smartcrawler.yaml"
name: "design_step_seeds_4"
arm:
  length: {value: 83, unit: "mm", source: designed, note: "design study design_step_seeds, design 4"}
  modules:
    - {name: "12in", pivot_radius: {value: 55, unit: "mm", source: assumed, note: "for 12 in pipes"}}
    - {name: "14in", pivot_radius: {value: 61, unit: "mm", source: designed, note: "design study design_step_seeds, design 4"}}
    - {name: "16in", pivot_radius: {value: 105, unit: "mm", source: assumed, note: "for 16 in pipes"}}
    - {name: "18in", pivot_radius: {value: 130, unit: "mm", source: assumed, note: "for 18 in pipes"}}
    - {name: "20in", pivot_radius: {value: 155, unit: "mm", source: assumed, note: "for 20 in pipes"}}
    - {name: "22in", pivot_radius: {value: 180, unit: "mm", source: assumed, note: "for 22 in pipes"}}
spring:
  stiffness: {value: 2.3, unit: "N/mm", source: designed, note: "design study design_step_seeds, design 4"}
  a: {value: 83, unit: "mm", source: designed, note: "design study design_step_seeds, design 4"}
  theta_max: {value: 70.3, unit: "deg", source: designed, note: "design study design_step_seeds, design 4"}
wheel:
  radius: {value: 71, unit: "mm", source: designed, note: "design study design_step_seeds, design 4"}
  friction: {value: 0.73, unit: "1", source: designed, note: "design study design_step_seeds, design 4"}
