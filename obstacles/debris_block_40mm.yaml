# A debris block (a brick fragment or a lost fitting) 40 mm tall, 80 mm long, 60 mm wide, under the
# robot's wheel 2 (arm 2 rolls at 60 deg from the floor toward +z).
obstacle: {kind: debris_block, height_mm: 40, length_mm: 80, width_mm: 60, angle_deg: 60}
