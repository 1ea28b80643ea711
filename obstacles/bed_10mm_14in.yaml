# A thin settled sediment bed in a 14 in main (docs/background.md, pipes and obstacles: sediment settles on the floor below about
# 0.25 m/s): 10 mm deep over 1.2 m with 0.3 m ramps, 5 mm voxels. Under the floor wheel of a robot
# rolled 60 deg; under the hull (124 mm above the floor) of a robot in the upright V stance.
# Regenerate the octree with: inpipe sediment build obstacles/bed_10mm_14in.yaml
sediment:
  kind: bed
  pipe_inner_diameter_in: 14
  resolution_mm: 5
  length_m: 1.2
  height_mm: 10
  ramp_m: 0.3
octree: bed_10mm_14in.bt
