# The SmartCrawler with the wheel gear motor every run used before the motor became a consistent
# one (issue 16 item 4): 100:1, eta 0.7, k_t 0.0136 N m/A, I0 0.05 A, 1.0 N m stall and 35 rad/s
# no-load at the output, a "small 12 V DC motor". No motor can have these constants: they need
# 47.6 V of back-EMF at no-load, and at the maximum-power point the motor would deliver more power
# than it draws at 12 V (docs/physics-findings.md section 5). Kept for the test that shows it
# (tests/unit/robot/test_wheel_motor_sets.cpp), the reactive rescue's current threshold derived
# from it (tests/unit/sim/test_rescue_threshold.cpp), and to replay findings measured with it
# (select it with a scenario's robot.file). Every other parameter is smartcrawler.yaml's.
#
# Every parameter is {value, unit, source, note}. source is one of
#   paper    - stated in the paper (note names the equation or section)
#   inferred - derived from the paper's numbers (note says how)
#   assumed  - not in the paper (note says why this value)
# The loader refuses a parameter without a unit it knows, a source, or a note.
name: smartcrawler_inconsistent_motor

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
  motor:
    gear_ratio:        {value: 100, unit: "1", source: assumed, note: "the paper does not name the wheel gear motor; a 100:1 micro gear motor"}
    efficiency:        {value: 0.7, unit: "1", source: assumed, note: "typical for a multi-stage spur/planetary gearhead"}
    torque_constant:   {value: 0.0136, unit: N m/A, source: assumed, note: "small 12 V DC motor"}
    no_load_current:   {value: 0.05, unit: A, source: assumed, note: "small DC motor"}
    stall_torque:      {value: 1.0, unit: N m, source: assumed, note: "output; covers the 0.4 N m of Fig. 6 with margin"}
    no_load_speed:     {value: 35, unit: rad/s, source: assumed, note: "output; 35 x 0.052 = 1.82 m/s, above the group's 1.56 m/s top speed"}
    max_continuous_torque: {value: 0.6, unit: N m, source: assumed, note: "gearhead rating; 1.5 x Fig. 6's largest torque"}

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
