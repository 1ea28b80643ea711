# Deep sediment dunes in a 14 in main: 4 dunes up to 95 mm on no base, drawn from seed 7, over
# 1.5 m with 0.3 m ramps, 5 mm voxels (obstacles/dunes_14in.yaml with the heights changed), for the
# upright V stance. docs/physics-findings.md section 8.
# Regenerate the octree with: inpipe sediment build benches/remeasure/section8/dunes_95mm_14in.yaml
sediment:
  kind: dunes
  pipe_inner_diameter_in: 14
  resolution_mm: 5
  length_m: 1.5
  height_mm: 95
  base_mm: 0
  ramp_m: 0.3
  count: 4
  seed: 7
octree: dunes_95mm_14in.bt
