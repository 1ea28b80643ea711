# Designed by the design study design_block_height (design_block_height.yaml), design 20.
# Result: largest paper_block height with Wilson lower bound >= 0.2 (rescue off): 10 mm; sweep trials passed 2/7; upper wheel's wall press 6.91777 N.
# Every value below is source designed: chosen by the study, not the paper's; the rest is the base robot's.
# Replay: build/benches/design_study benches/studies/design_block_height.yaml --out DIR  (its designs.csv row 20; the trials' resolved scenarios,
# with this robot inline, are local/0020/trials/000000.yaml and the following files there; `inpipe run FILE` runs one).
base: "../smartcrawler.yaml"
name: "design_block_height_20"
arm:
  length: {value: 105, unit: "mm", source: designed, note: "design study design_block_height, design 20"}
  modules:
    - {name: "12in", pivot_radius: {value: 55, unit: "mm", source: assumed, note: "for 12 in pipes"}}
    - {name: "14in", pivot_radius: {value: 58, unit: "mm", source: designed, note: "design study design_block_height, design 20"}}
    - {name: "16in", pivot_radius: {value: 105, unit: "mm", source: assumed, note: "for 16 in pipes"}}
    - {name: "18in", pivot_radius: {value: 130, unit: "mm", source: assumed, note: "for 18 in pipes"}}
    - {name: "20in", pivot_radius: {value: 155, unit: "mm", source: assumed, note: "for 20 in pipes"}}
    - {name: "22in", pivot_radius: {value: 180, unit: "mm", source: assumed, note: "for 22 in pipes"}}
spring:
  stiffness: {value: 4.3, unit: "N/mm", source: designed, note: "design study design_block_height, design 20"}
  a: {value: 105, unit: "mm", source: designed, note: "design study design_block_height, design 20"}
  theta_max: {value: 65.6, unit: "deg", source: designed, note: "design study design_block_height, design 20"}
wheel:
  radius: {value: 57, unit: "mm", source: designed, note: "design study design_block_height, design 20"}
  friction: {value: 0.75, unit: "1", source: designed, note: "design study design_block_height, design 20"}
