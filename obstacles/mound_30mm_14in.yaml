# A small sediment mound on the floor of a 14 in main: 30 mm peak, 0.4 m long, 0.2 m wide, at 5 mm
# voxels (docs/background.md, FCL 0.7 and OctoMap: ~4,900 leaves). It lies between the robot's lower wheels (in the V stance they
# touch the wall about 55 deg either side of the floor, 75 mm above it), under the body only.
# Regenerate the octree with: inpipe sediment build obstacles/mound_30mm_14in.yaml
sediment:
  kind: mound
  pipe_inner_diameter_in: 14
  resolution_mm: 5
  length_m: 0.4
  height_mm: 30
  width_mm: 200
octree: mound_30mm_14in.bt
