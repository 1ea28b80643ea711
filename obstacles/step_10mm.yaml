# A joint offset: the next pipe's bore 10 mm smaller all round for 0.5 m (a misaligned spigot or
# a lining repair), with sharp faces.
obstacle: {kind: step, height_mm: 10, length_mm: 500, angle_deg: 0, span_deg: 360}
