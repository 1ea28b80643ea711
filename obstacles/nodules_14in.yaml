# Tuberculation: 40 corrosion nodules up to 15 mm high over 1 m of the lower half of an old
# cast-iron main, placed from seed 3.
obstacle: {kind: nodules, height_mm: 15, length_mm: 1000, angle_deg: 0, span_deg: 180, count: 40, seed: 3}
