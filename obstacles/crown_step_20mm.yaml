# A joint offset on the crown: a 20 mm lip over 75 deg of the wall at the top of the pipe, 80 mm
# long (a misaligned spigot or a patch of encrustation hanging from the crown), with sharp faces.
# In the upright V stance it lies in the track of wheel 1, the upper wheel (angle 180 deg = crown).
obstacle: {kind: step, height_mm: 20, length_mm: 80, angle_deg: 180, span_deg: 75}
