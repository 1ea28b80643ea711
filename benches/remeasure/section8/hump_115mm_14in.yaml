# A 115 mm sediment hump across the whole floor of a 14 in main (a cos^2 mound 0.6 m long, as wide
# as the bore, so that it meets the lower wheels of the upright V stance), 5 mm voxels.
# docs/physics-findings.md section 8.
# Regenerate the octree with: inpipe sediment build benches/remeasure/section8/hump_115mm_14in.yaml
sediment:
  kind: mound
  pipe_inner_diameter_in: 14
  resolution_mm: 5
  length_m: 0.6
  height_mm: 115
  width_mm: 356
octree: hump_115mm_14in.bt
