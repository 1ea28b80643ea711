# An internal girth-weld bead: 1 mm high, 10 mm wide (obstacles/weld_bead_5mm.yaml with the height changed).
obstacle: {kind: weld_bead, height_mm: 1, length_mm: 10}
