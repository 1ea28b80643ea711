# Unknown key: pipe.lenght_m is a typo of length_m.
robot: {file: ../../../robots/smartcrawler.yaml}
pipe:
  inner_diameter_in: 14
  lenght_m: 4
