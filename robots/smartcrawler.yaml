# The in-pipe robot of "A Self-rescue Mechanism for an In-pipe Robot for Large Obstacle Negotiation
# in Water Distribution Systems" (Kazeminasab et al.): a central processor, three spring-loaded arm
# modules at 120 deg, a gear-motor wheel on each arm, and three auxiliary gear motors that retract
# the arms through strings.
#
# Every parameter is {value, unit, source, note}. source is one of
#   paper    - stated in the paper (note names the equation or section)
#   inferred - derived from the paper's numbers (note says how)
#   assumed  - not in the paper (note says why this value)
# The loader refuses a parameter without a unit it knows, a source, or a note.
name: smartcrawler

body:
  mass:        {value: 0.40, unit: kg, source: assumed, note: "total 0.64 kg (inferred, see arm.mass) minus 3 x (arm 0.05 + wheel 0.03)"}
  radius:      {value: 40, unit: mm, source: assumed, note: "central processor hosts battery and electronics (Sec. II); sized to fit inside the smallest arm module"}
  length:      {value: 240, unit: mm, source: assumed, note: "cylinder with two hemispherical ends (the paper's eq. 14 decomposition); proportion from Fig. 1"}
  friction:    {value: 0.3, unit: "1", source: assumed, note: "plastic hull on a wet pipe wall; only matters if the hull touches the wall"}

arm:
  length:      {value: 82, unit: mm, source: paper, note: "a = OB, Sec. III-A eq. (1); the normal force acts at lever a*cos(beta), so the wheel axle is at a from O"}
  mass:        {value: 0.05, unit: kg, source: assumed, note: "arm bar plus the wheel gear-motor stator mounted at its tip (Sec. II)"}
  com_from_pivot: {value: 60, unit: mm, source: assumed, note: "the motor at the tip dominates the arm's mass"}
  pivot_axial_offset: {value: 55, unit: mm, source: assumed, note: "pivots ahead of the body centre so that the trailing wheels' contact ring lies near the robot's centre of mass in the default pipe"}
  damping:     {value: 0.02, unit: "N m s/rad", source: assumed, note: "explicit joint damping (Bullet ignores m_jointDamping); about 0.4 of critical for the spring's rotational stiffness and the arm+wheel inertia"}
  modules:
    # Pivot radius of each modular arm (Sec. II: modular arms adapt the robot to 9-22 in pipes).
    # Values assumed: chosen so that in the named pipe the settled robot (lower arms on their fold
    # stop, see docs/physics-findings.md) keeps its upper arm near the middle of its range.
    - {name: 12in, pivot_radius: {value: 55, unit: mm, source: assumed, note: "for 12 in pipes"}}
    - {name: 14in, pivot_radius: {value: 80, unit: mm, source: assumed, note: "for 14 in pipes (default pipe)"}}
    - {name: 16in, pivot_radius: {value: 105, unit: mm, source: assumed, note: "for 16 in pipes"}}
    - {name: 18in, pivot_radius: {value: 130, unit: mm, source: assumed, note: "for 18 in pipes"}}
    - {name: 20in, pivot_radius: {value: 155, unit: mm, source: assumed, note: "for 20 in pipes"}}
    - {name: 22in, pivot_radius: {value: 180, unit: mm, source: assumed, note: "for 22 in pipes"}}

spring:
  stiffness:   {value: 3, unit: N/mm, source: paper, note: "Sec. III-A: 'We chose the stiffness to be 3 N/mm'"}
  t:           {value: 13, unit: mm, source: paper, note: "t = OA, Sec. III-A"}
  a:           {value: 82, unit: mm, source: paper, note: "a = OB, Sec. III-A"}
  theta_min:   {value: 20, unit: deg, source: paper, note: "Sec. III-A: range of theta 20-66 deg at k = 3 N/mm; used as the arm's raised joint stop"}
  theta_max:   {value: 66, unit: deg, source: paper, note: "Sec. III-A: range of theta 20-66 deg; used as the arm's fold joint stop"}

wheel:
  radius:      {value: 52, unit: mm, source: inferred, note: "Fig. 6: 0.11 N m at rest on 0 deg with 6.3 N drag gives r_w = 3 x 0.11 / 6.3 = 52 mm (tau = F_D r_w / 3)"}
  mass:        {value: 0.03, unit: kg, source: assumed, note: "wheel and hub; its spin inertia is that of a disc"}
  friction:    {value: 0.6, unit: "1", source: assumed, note: "rubber tyre on a wet PVC / cement-lined wall; Bullet multiplies it by the wall's 1.0"}
  # The wheel gear motor. All values assumed: the paper does not name it. Round values of the class
  # of a 22 mm, 12 V graphite-brushed DC motor with a two-stage planetary gearhead (the class of
  # maxon's DCX 22 with a GPX 22 head, or Faulhaber's 2232 SR with a 22F head), not copied from a
  # catalogue line. Its constants agree with one another (the loader checks back-EMF at no-load =
  # U - I0 R, stall = k_t U / R x N x eta, k_t k_n = 1, power in >= power out, within 1 %); the
  # speed-torque line is the earlier set's (stall about 1 N m, no-load about 35 rad/s), whose
  # electrical side could not exist (robots/smartcrawler_inconsistent_motor.yaml, docs/physics-findings.md
  # section 5).
  motor:
    supply_voltage:      {value: 12, unit: V, source: assumed, note: "a 12 V winding of a 22 mm brushed DC motor (the earlier set's 12 V, smartcrawler_inconsistent_motor.yaml)"}
    terminal_resistance: {value: 3.0, unit: ohm, source: assumed, note: "22 mm brushed motor, 12 V winding: stall current 12 / 3 = 4 A"}
    torque_constant:     {value: 0.0117, unit: N m/A, source: assumed, note: "12 V winding of the same motor; back-EMF at no-load 0.0117 x 29 x 34.87 = 11.83 V = 12 - 0.05 x 3"}
    speed_constant:      {value: 816, unit: rpm/V, source: assumed, note: "1 / torque_constant: 1 / 0.0117 V s/rad = 85.5 rad/s/V"}
    no_load_current:     {value: 0.05, unit: A, source: assumed, note: "22 mm brushed motor, 12 V winding"}
    gear_ratio:          {value: 29, unit: "1", source: assumed, note: "two-stage planetary head; brings the motor's 9660 rpm no-load to about 35 rad/s at the wheel (1.81 m/s on the 52 mm wheel, above the group's 1.56 m/s top speed)"}
    efficiency:          {value: 0.75, unit: "1", source: assumed, note: "two-stage planetary gearhead at its rated point"}
    no_load_speed:       {value: 333, unit: rpm, source: assumed, note: "output: (U - I0 R) / (k_t N) = 11.85 / (0.0117 x 29) = 34.9 rad/s"}
    stall_torque:        {value: 1.02, unit: N m, source: assumed, note: "output: k_t U / R x N x eta = 0.0117 x 4 x 29 x 0.75 = 1.018 N m; covers the 0.4 N m of Fig. 6 with margin"}
    max_continuous_torque: {value: 0.6, unit: N m, source: assumed, note: "gearhead rating: 1.5 x Fig. 6's largest torque; the reactive rescue's current threshold is the current at this torque (sim/assets.cpp)"}

rescue:
  motor:
    nominal_torque:    {value: 8.58, unit: N mm, source: paper, note: "EC 20 flat 5 W, Sec. III-B"}
    gear_ratio:        {value: 270, unit: "1", source: paper, note: "GP 22 C planetary gearhead 270:1, Sec. III-B (8.58 x 270 = 2316.6 N mm, the paper's capacity)"}
    efficiency:        {value: 0.59, unit: "1", source: assumed, note: "the paper's 2316.6 N mm leaves out gearbox losses; a four-stage planetary head is of this order. The actuator uses this efficiency"}
    torque_constant:   {value: 0.0103, unit: N m/A, source: assumed, note: "order of a 5 W flat brushless motor"}
    no_load_current:   {value: 0.04, unit: A, source: assumed, note: "order of a 5 W flat brushless motor"}
    no_load_speed:     {value: 3.5, unit: rad/s, source: assumed, note: "output; about 9000 rpm / 270"}
    max_continuous_torque: {value: 2.0, unit: N m, source: paper, note: "Sec. III-B: GP 22 C, 0.5-2.0 N m"}
  spool_radius:        {value: 5, unit: mm, source: assumed, note: "small spool on the gearhead shaft"}
  anchor_from_pivot:   {value: 40, unit: mm, source: assumed, note: "anchor on the arm's dorsal side (Fig. 5b), about half way along the arm"}
  anchor_dorsal_offset: {value: 5, unit: mm, source: assumed, note: "anchor boss under the arm"}
  spool_axial_from_pivot: {value: -60, unit: mm, source: assumed, note: "the platform sits under the arm (Sec. III-B), behind the pivot"}
  spool_radial_from_pivot: {value: -10, unit: mm, source: assumed, note: "platform recessed into the central processor"}
  string_stiffness:    {value: 5000, unit: N/m, source: assumed, note: "0.5 mm nylon monofilament, E = 3 GPa, about 0.1 m long: EA/L ~ 6 kN/m"}
  string_damping:      {value: 5, unit: N s/m, source: assumed, note: "material damping; keeps the tension-only element from ringing at 1 kHz"}

drag:
  speed1:      {value: 0, unit: m/s, source: paper, note: "Sec. IV-C: 6.3 N when the robot is stopped"}
  force1:      {value: 6.3, unit: N, source: paper, note: "Sec. IV-C"}
  speed2:      {value: 0.3, unit: m/s, source: paper, note: "Sec. IV-C: 18 N when moving at 0.3 m/s"}
  force2:      {value: 18, unit: N, source: paper, note: "Sec. IV-C; the fit F = c (v_flow + v)^2 through both points gives v_flow and c"}
