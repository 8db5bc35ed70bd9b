# Table 6.1 of the dissertation for the ACAH control system in hover, per axis, for a RIGID
# aircraft: acah_hover.yaml without what only a flexible aircraft with structural feedback has
# (the margins re-checked with the structural feedback cut, the structural-strain RMS soft spec,
# the check of the 10-18 rad/s structural band). Everything else is the same entry for entry.
# Axis names follow the design files: roll (lateral), yaw (directional), pitch (longitudinal),
# heave. Entries with `axes:` are kept for the axes a design has; entries with a fixed `axis:`
# label (eigenvalues, strain) always. Provenance of every boundary: see each spec's docstring
# (workbench/specs/*.py) and reference/hq_boundaries.md; values marked there "assumed" are
# parameters a design may override (`specs: {set: specs/acah_hover.yaml, override: {...}}`).
name: acah_hover_rigid
description: ACAH hover optimisation specifications for a rigid aircraft (dissertation Table 6.1 without the structural specs)
source: dissertation Table 6.1, Sec. 6.2 (hard/soft/summed/check), Sec. 6.3.1, 6.3.3, 6.3.4
specs:
  # ---------------------------------------------------------------- hard
  - {spec: EigLcG1, axis: all}
  - {spec: StbMgG1, axes: [roll, yaw, pitch, heave]}            # 6 dB / 45 deg, 0.1-12 rad/s
  - {spec: StbMgG2, axes: [roll, yaw, pitch, heave]}            # 8 dB / 60 deg, 10-40 rad/s
  - {spec: NicMgG1, axes: [roll, yaw, pitch, heave]}
  - {spec: NicMgSt, axes: [roll, yaw, pitch, heave]}
  # ---------------------------------------------------------------- soft
  - spec: ModFoG2
    axes: [roll, yaw, pitch, heave]
    parameters: {w_range: [0.1, 10.0]}      # Table 6.1 footnote: 4 rad/s for the flexible-wing cases
  - spec: DstBwG1                           # Sec. 6.3.4 (ADS-33E): phi 0.9, psi 0.7, theta 0.5, heave 1.0
    axes: [roll, yaw, pitch, heave]
    per_axis:
      roll: {level12: 0.9}
      yaw: {level12: 0.7}
      pitch: {level12: 0.5}
      heave: {level12: 1.0}
  - {spec: DstPkG1, axes: [roll, yaw, pitch, heave], parameters: {level12: 5.0}}
  - spec: CrsMnG2                           # Sec. 6.3.1: 2.0 rad/s lat/dir/lon, 1.5 rad/s heave
    axes: [roll, yaw, pitch, heave]
    per_axis:
      roll: {level12: 2.0}
      yaw: {level12: 2.0}
      pitch: {level12: 2.0}
      heave: {level12: 1.5, level23: 0.75}
  - {spec: OlpOpG1, axes: [roll, yaw, pitch, heave]}
  - {spec: FreHeH1, axes: [heave]}
  - {spec: EigDpG1, axis: band_0_5, parameters: {band: [0.0, 5.0]}}
  - {spec: EigDpG1, axis: band_5_10, parameters: {band: [5.0, 10.0]}}
  # ---------------------------------------------------------------- summed objective
  - spec: CrsLnG1
    axes: [roll, yaw, pitch, heave]
    per_axis:
      heave: {level12: 1.5, level23: 3.0}
  - spec: RmsAcG1
    axes: [roll, yaw, pitch, heave]
    type: summed
    parameters: {path: turbulence_actuator, w_range: [0.1, 100.0]}
  # ---------------------------------------------------------------- check only
  - spec: BnwAtH1                           # Lat (roll) and Dir (yaw) in Table 6.1; pitch in Fig. 6.29
    axes: [roll, pitch, yaw]
    per_axis:
      yaw: {response_type: rate, integrate_rate: true}   # rate-command yaw: bandwidth of heading
