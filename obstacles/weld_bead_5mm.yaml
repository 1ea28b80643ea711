# An internal girth-weld bead: 5 mm high (docs/background.md, pipes and obstacles: 3-6 mm allowed by common standards), 10 mm wide.
obstacle: {kind: weld_bead, height_mm: 5, length_mm: 10}
