# The design assessment of scenes/harbour_entrance.yaml (issue 23's worked example): the paper's
# buoy on 16 mm studless chain and a 2 t sinker at a harbour entrance, over the site's year and a
# 50-year storm, for a 20-year design life. Run it with
#
#   buoysim assess scenes/harbour_entrance.assess.yaml -o output/harbour_entrance_assessment
#
# The site is illustrative, not measured: a harbour entrance open to one sector (the waves and
# the wind go towards 60 deg, into the entrance), in 15 m of water, with a semi-diurnal tide.
# - Sea states: 8 classes of significant height H_s from 0.25 to 2.5 m, with peak periods of a
#   fetch-limited sea (T_p about 4.8 sqrt(H_s) s, 3 s for the smallest); their probabilities of
#   occurrence (0.22, 0.22, 0.18, 0.14, 0.10, 0.07, 0.05, 0.02) fall off as a scatter diagram's
#   marginal does. The operating conditions carry no wind: the windage of the 1 m buoy is small
#   beside the current's drag; only the storm has wind (a condition may carry one: the statics
#   converge where 9-20 m/s of wind against the ebb balances the current; README).
# - Tide: each sea state occurs half the time on the flood (0.8 m/s towards 90 deg, into the
#   harbour) and half on the ebb (0.9 m/s towards 270 deg, out of it, against the waves): 16
#   conditions whose probabilities sum to 1.
# - Design storm: the 50-year storm at the entrance, H_s 3.0 m, T_p 8 s (below the depth's
#   breaking limit of about 0.6 x 15 m), on a 1.2 m/s ebb against it, with a 25 m/s wind; 5
#   seeds of the random sea.
# - Checks, with the defaults of the sources in scenes/ASSESS.md: the chain's proof load over
#   its largest tension at least 5 (IALA G1066 / CALMAR), the sinker's holding at least 1.5, no
#   uplift at the sinker, chain on the seabed at the sinker under the largest pull, the buoy's
#   top never awash, the watch circle within 42 m of the sinker (the fairway's allowance), and
#   a fatigue life of 3 x 20 years (API RP 2SK).
name: harbour_entrance_assessment
description: An illustrative site at a harbour entrance; the chain's strength is grade U2's.
scene: harbour_entrance.yaml
set: {simulation.duration_s: 900, simulation.analysis_start_s: 120}
design_life_years: 20

conditions:
  - {name: hs025_flood, probability: 0.11,
     waves: {height_m: 0.25, period_s: 3},
     current: {speed_m_s: 0.8, direction_deg: 90}}
  - {name: hs025_ebb, probability: 0.11,
     waves: {height_m: 0.25, period_s: 3},
     current: {speed_m_s: 0.9, direction_deg: 270}}
  - {name: hs050_flood, probability: 0.11,
     waves: {height_m: 0.5, period_s: 3.8},
     current: {speed_m_s: 0.8, direction_deg: 90}}
  - {name: hs050_ebb, probability: 0.11,
     waves: {height_m: 0.5, period_s: 3.8},
     current: {speed_m_s: 0.9, direction_deg: 270}}
  - {name: hs075_flood, probability: 0.09,
     waves: {height_m: 0.75, period_s: 4.5},
     current: {speed_m_s: 0.8, direction_deg: 90}}
  - {name: hs075_ebb, probability: 0.09,
     waves: {height_m: 0.75, period_s: 4.5},
     current: {speed_m_s: 0.9, direction_deg: 270}}
  - {name: hs100_flood, probability: 0.07,
     waves: {height_m: 1, period_s: 5.2},
     current: {speed_m_s: 0.8, direction_deg: 90}}
  - {name: hs100_ebb, probability: 0.07,
     waves: {height_m: 1, period_s: 5.2},
     current: {speed_m_s: 0.9, direction_deg: 270}}
  - {name: hs125_flood, probability: 0.05,
     waves: {height_m: 1.25, period_s: 5.8},
     current: {speed_m_s: 0.8, direction_deg: 90}}
  - {name: hs125_ebb, probability: 0.05,
     waves: {height_m: 1.25, period_s: 5.8},
     current: {speed_m_s: 0.9, direction_deg: 270}}
  - {name: hs150_flood, probability: 0.035,
     waves: {height_m: 1.5, period_s: 6.3},
     current: {speed_m_s: 0.8, direction_deg: 90}}
  - {name: hs150_ebb, probability: 0.035,
     waves: {height_m: 1.5, period_s: 6.3},
     current: {speed_m_s: 0.9, direction_deg: 270}}
  - {name: hs200_flood, probability: 0.025,
     waves: {height_m: 2, period_s: 7},
     current: {speed_m_s: 0.8, direction_deg: 90}}
  - {name: hs200_ebb, probability: 0.025,
     waves: {height_m: 2, period_s: 7},
     current: {speed_m_s: 0.9, direction_deg: 270}}
  - {name: hs250_flood, probability: 0.01,
     waves: {height_m: 2.5, period_s: 7.6},
     current: {speed_m_s: 0.8, direction_deg: 90}}
  - {name: hs250_ebb, probability: 0.01,
     waves: {height_m: 2.5, period_s: 7.6},
     current: {speed_m_s: 0.9, direction_deg: 270}}

design_storms:
  - name: storm_50y
    return_period_years: 50
    seeds: 5
    waves: {height_m: 3.0, period_s: 8.0}
    current: {speed_m_s: 1.2, direction_deg: 270}
    wind: {speed_m_s: 25, direction_deg: 60}

checks:
  line_safety: {minimum_factor: 5, against: proof_load}
  sinker_holding: {minimum_factor: 1.5}
  anchor_uplift: {maximum_share: 0}
  chain_on_seabed: {minimum_length_m: 1}
  reserve_buoyancy: {minimum_freeboard_m: 0, maximum_awash_share: 0}
  watch_circle: {allowed_radius_m: 42}
  fatigue: {life_factor: 3}
