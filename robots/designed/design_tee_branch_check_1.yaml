# Designed by the design study design_tee_branch_check (design_tee_branch_check.yaml), design 1.
# Result: scenario trials passed 0/4; upper wheel's wall press 7.14219 N.
# Every value below is source designed: chosen by the study, not the paper's; the rest is the base robot's.
# Replay: build/benches/design_study benches/studies/design_tee_branch_check.yaml --out DIR  (its designs.csv row 1; the trials' resolved scenarios,
# with this robot inline, are initial/trials/000000.yaml and the following files there; `inpipe run FILE` runs one).
base: "../smartcrawler.yaml"
name: "design_tee_branch_check_1"
arm:
  length: {value: 93, unit: "mm", source: designed, note: "design study design_tee_branch_check, design 1"}
spring:
  a: {value: 93, unit: "mm", source: designed, note: "design study design_tee_branch_check, design 1"}
  theta_max: {value: 79.2, unit: "deg", source: designed, note: "design study design_tee_branch_check, design 1"}
