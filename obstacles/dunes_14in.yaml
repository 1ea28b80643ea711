# Sediment dunes on a thin bed in a 14 in main: a 6 mm base with 4 dunes up to 12 mm above it,
# drawn from seed 7, over 1.5 m with 0.3 m ramps, 5 mm voxels. Sized, like the other deposits, for
# the floor wheel of a robot rolled 60 deg.
# Regenerate the octree with: inpipe sediment build obstacles/dunes_14in.yaml
sediment:
  kind: dunes
  pipe_inner_diameter_in: 14
  resolution_mm: 5
  length_m: 1.5
  height_mm: 12
  base_mm: 6
  ramp_m: 0.3
  count: 4
  seed: 7
octree: dunes_14in.bt
