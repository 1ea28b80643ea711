# Robot file: body.mass has no note.
name: missing_note
body:
  mass: {value: 0.4, unit: kg, source: assumed}
