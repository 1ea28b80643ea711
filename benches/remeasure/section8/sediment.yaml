# Section 8's sediment explorations at the repository's defaults: the upright V stance over a
# 110 mm bed, a 115 mm hump and 95 mm dunes (deep enough to reach the lower wheels), and the Y
# stance (rolled 60 deg) over a 25 mm mound. Seeds 1-4. Run by benches/remeasure/explore8.sh.
kind: scenario_set
name: s8_sediment
scenarios:
  - sediment_bed_110mm_upright.yaml
  - sediment_hump_115mm_upright.yaml
  - sediment_dunes_95mm_upright.yaml
  - sediment_mound_25mm_rolled60.yaml
seeds: {first: 1, last: 4}
