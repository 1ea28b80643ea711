# Designed by the design study design_block_seeds (design_block_seeds.yaml), design 3.
# Result: largest paper_block height with Wilson lower bound >= 0.65 (rescue off): 10 mm; sweep trials passed 48/88; upper wheel's wall press 6.91777 N.
# Every value below is source designed: chosen by the study, not the paper's; the rest is the base robot's.
# Replay: build/benches/design_study benches/studies/design_block_seeds.yaml --out DIR  (its designs.csv row 3; the trials' resolved scenarios,
# with this robot inline, are initial/trials/000264.yaml and the following files there; `inpipe run FILE` runs one).
base: "../smartcrawler.yaml"
name: "design_block_seeds_3"
arm:
  length: {value: 105, unit: "mm", source: designed, note: "design study design_block_seeds, design 3"}
  modules:
    - {name: "12in", pivot_radius: {value: 55, unit: "mm", source: assumed, note: "for 12 in pipes"}}
    - {name: "14in", pivot_radius: {value: 58, unit: "mm", source: designed, note: "design study design_block_seeds, design 3"}}
    - {name: "16in", pivot_radius: {value: 105, unit: "mm", source: assumed, note: "for 16 in pipes"}}
    - {name: "18in", pivot_radius: {value: 130, unit: "mm", source: assumed, note: "for 18 in pipes"}}
    - {name: "20in", pivot_radius: {value: 155, unit: "mm", source: assumed, note: "for 20 in pipes"}}
    - {name: "22in", pivot_radius: {value: 180, unit: "mm", source: assumed, note: "for 22 in pipes"}}
spring:
  stiffness: {value: 4.3, unit: "N/mm", source: designed, note: "design study design_block_seeds, design 3"}
  a: {value: 105, unit: "mm", source: designed, note: "design study design_block_seeds, design 3"}
  theta_max: {value: 65.6, unit: "deg", source: designed, note: "design study design_block_seeds, design 3"}
wheel:
  radius: {value: 57, unit: "mm", source: designed, note: "design study design_block_seeds, design 3"}
  friction: {value: 0.75, unit: "1", source: designed, note: "design study design_block_seeds, design 3"}
