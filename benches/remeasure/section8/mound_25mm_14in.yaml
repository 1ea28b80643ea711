# A 25 mm sediment mound, 0.6 m long and 0.25 m wide, on the floor of a 14 in main, 5 mm voxels,
# for the floor wheel of a robot rolled 60 deg (the Y stance). docs/physics-findings.md section 8.
# Regenerate the octree with: inpipe sediment build benches/remeasure/section8/mound_25mm_14in.yaml
sediment:
  kind: mound
  pipe_inner_diameter_in: 14
  resolution_mm: 5
  length_m: 0.6
  height_mm: 25
  width_mm: 250
octree: mound_25mm_14in.bt
