# A deep sediment bed in a 14 in main, deep enough to reach the lower wheels of the upright V stance
# (they touch the wall 75 mm above the floor): 110 mm over 1.2 m with 0.3 m ramps, 5 mm voxels
# (obstacles/bed_10mm_14in.yaml with the depth changed). docs/physics-findings.md section 8.
# Regenerate the octree with: inpipe sediment build benches/remeasure/section8/bed_110mm_14in.yaml
sediment:
  kind: bed
  pipe_inner_diameter_in: 14
  resolution_mm: 5
  length_m: 1.2
  height_mm: 110
  ramp_m: 0.3
octree: bed_110mm_14in.bt
