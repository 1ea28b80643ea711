# The SmartCrawler with a wheel gear motor whose constants agree with one another: every parameter
# of smartcrawler.yaml except the wheel motor below. Selected explicitly (a scenario's robot.file);
# smartcrawler.yaml keeps the motor every run has used so far.
#
# Why: smartcrawler.yaml's wheel motor (100:1, 0.0136 N m/A, 35 rad/s no-load, 1.0 N m stall, a
# "small 12 V DC motor") cannot exist: its torque constant and no-load speed need 47.6 V of
# back-EMF, and at its maximum-power point it would deliver more power than it draws at 12 V
# (docs/physics-findings.md section 5). The set below keeps that motor's speed-torque line (stall
# about 1 N m, no-load about 35 rad/s: the drive is nearly unchanged) and makes the electrical side
# agree with it; the winding current, the reactive rescue's signal, is about 3.7 times today's.
# The loader checks the relations (back-EMF at no-load = U - I0 R, stall = k_t U / R x N x eta,
# k_t k_n = 1, power in >= power out) within 1 %.
#
# All values assumed. The paper does not name its wheel motor. They are round values of the class
# of a 22 mm, 12 V graphite-brushed DC motor with a two-stage planetary gearhead (the class of
# maxon's DCX 22 with a GPX 22 head, or Faulhaber's 2232 SR with a 22F head); they are not copied
# from a catalogue line.
base: smartcrawler.yaml
name: smartcrawler_consistent_motor

wheel:
  motor:
    supply_voltage:      {value: 12, unit: V, source: assumed, note: "the 12 V of smartcrawler.yaml's wheel motor; a 12 V winding of a 22 mm brushed DC motor"}
    terminal_resistance: {value: 3.0, unit: ohm, source: assumed, note: "22 mm brushed motor, 12 V winding: stall current 12 / 3 = 4 A"}
    torque_constant:     {value: 0.0117, unit: N m/A, source: assumed, note: "12 V winding of the same motor; back-EMF at no-load 0.0117 x 29 x 34.87 = 11.83 V = 12 - 0.05 x 3"}
    speed_constant:      {value: 816, unit: rpm/V, source: assumed, note: "1 / torque_constant: 1 / 0.0117 V s/rad = 85.5 rad/s/V"}
    no_load_current:     {value: 0.05, unit: A, source: assumed, note: "22 mm brushed motor, 12 V winding"}
    gear_ratio:          {value: 29, unit: "1", source: assumed, note: "two-stage planetary head; brings the motor's 9660 rpm no-load to about 35 rad/s at the wheel (1.81 m/s on the 52 mm wheel, above the group's 1.56 m/s top speed)"}
    efficiency:          {value: 0.75, unit: "1", source: assumed, note: "two-stage planetary gearhead at its rated point"}
    no_load_speed:       {value: 333, unit: rpm, source: assumed, note: "output: (U - I0 R) / (k_t N) = 11.85 / (0.0117 x 29) = 34.9 rad/s"}
    stall_torque:        {value: 1.02, unit: N m, source: assumed, note: "output: k_t U / R x N x eta = 0.0117 x 4 x 29 x 0.75 = 1.018 N m; covers the 0.4 N m of Fig. 6 with margin"}
    max_continuous_torque: {value: 0.6, unit: N m, source: assumed, note: "gearhead rating, as smartcrawler.yaml: 1.5 x Fig. 6's largest torque"}
