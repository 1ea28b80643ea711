# A sediment mound on the floor of a 14 in main: 15 mm peak, 0.5 m long, 0.2 m wide, 5 mm voxels.
# Sized for a wheel on the floor: a robot rolled 60 deg (wheel 2 on the floor, arms 1 and 3 pressing
# at 60 deg either side of the crown) rides over it on wheel 2 while the upper arms fold; the upper
# arms' stroke from their rolled stance to the fold stop is about 20 mm of reach (docs/physics-findings.md).
# Regenerate the octree with: inpipe sediment build obstacles/mound_15mm_14in.yaml
sediment:
  kind: mound
  pipe_inner_diameter_in: 14
  resolution_mm: 5
  length_m: 0.5
  height_mm: 15
  width_mm: 200
octree: mound_15mm_14in.bt
