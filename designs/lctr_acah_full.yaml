# LCTR2 hover ACAH design on the full-order plant of models/lctr2.yaml (63 states: rigid body,
# Pitt-Peters inflow, 2 x 4 hingeless blades with flap and lag in multi-blade coordinates, three
# modes per wing, pinned nacelles; Sec. 4.2.1 / 4.3.1), all four axes (Ch. 6, Fig. 6.1), plus the
# longitudinal TRC outer loop on the nacelles that holds the hover speed mode (Sec. 6.1.3.2, 6.2.1).
#
# Plant: trimmed and linearized on demand from the aircraft file (cached under reports/.cache by
# the file's content hash; ~35 s the first time). The model itself outputs the nacelle hinge rates
# angle_dot_nacelle_<side> and the inertial climb rate hdot; the nacelle torques stay in lbf ft
# (LinearModel.connect equilibrates before judging the nacelle loop, so the 1e5 lbf ft unit of the
# earlier plant file is no longer needed). The heading psi is dropped (drop_states): nothing
# depends on it, and its eigenvalue at 0, which no gain moves, would keep EigLcG1 at its boundary.
#
# Why the TRC loop (measured on the plant of commit 2688df9, shafts 4 deg forward; see the notes
# of issue 10):
#  * The pitch loop itself is fine once its gains match the plant: M_dlon = -0.041 rad/s^2/in
#    (quasi-static, nacelles closed; nose down for forward stick), so K_theta ~ -40 in/rad and
#    K_q ~ -45 in/(rad/s) give the 2 rad/s crossover. The earlier start (-10, -4) crossed at
#    0.18 rad/s, which is why the 0.66 rad/s pitch/speed oscillation looked untouchable.
#  * What attitude hold cannot fix is the speed root: with theta held by the PI loop, u obeys
#    u' = (X_u - X_dlon M_u / M_dlon) u = (-0.111 + 0.80 x 0.0061 / 0.041) u ~ +0.007 u, i.e.
#    the hub-height coupling makes the stick's X force beat the speed damping (X_u = -0.11 1/s,
#    M_u = 0.0061 rad/s^2/(ft/s), X_dlon = 0.80 ft/s^2/in). The eigenvalue +0.007 1/s sits in u
#    and the pitch integrator whatever the attitude gains are (EigLcG1 Level 3).
#  * A u feedback into the pitch channel is cancelled by the attitude integrator at these low
#    frequencies; putting u into the attitude integrator (attitude trades for speed) stabilises
#    the root but ruins pitch disturbance rejection (DstBwG1.pitch 0.01 rad/s).
#  * The dissertation's longitudinal TRC uses the nacelle angle (Sec. 6.1.3.2) with a u PI loop
#    at 1/5 of the ACAH crossover (Sec. 6.2.1). Both nacelle loops here share one command
#    (nacelle_angle_cmd), the axis longitudinal_trc feeds u back to it; the speed root moves to
#    about -0.05 1/s and the ACAH attitude loops are untouched. Its stick dlon_trc is the TRC
#    inceptor of Eqn 6.3 (10 ft/s/in, 5 s); in ACAH flight it is simply not moved. Lateral TRC
#    needs symmetric lateral cyclic, which the model's mixing does not have; the lateral speed
#    root is stable (about -0.04 1/s) under ACAH.
#
# Architecture (Ch. 6): model following with ACAH in roll (Eqn 6.1: 0.2 rad/in, 1 rad/s, 1.0) and
# pitch (1.45 damping), yaw rate command (Eqn 6.2: 0.15 rad/s/in, 0.7 s), heave rate command
# (10 ft/s/in, 0.76 s); first-order inverses fitted (Sec. 6.1.4) over 1-10 rad/s in roll and heave
# and over 1-4 rad/s in pitch and yaw, below the lightly damped regressive lag modes of this rotor
# (4.3-4.7 rad/s, damping ~0.07, which dent q/dlon and r/dped at ~5 rad/s); the TRC inverse is
# the integrator u/nacelle ~ -32/s (gain -3200, 100 s) with the ACAH loops closed. PID with
# integral ratio crossover/5 (Sec. 6.1.7.1); notches on the rate feedback (Eqn 6.4) at the coupled
# wing modes of the plant the control laws see (nacelle loops closed; structural_modes of
# tests/support/lctr2.py, then test_lctr2_support.py; models/lctr2.yaml of commit 12af728): antisym beam 16.5
# (p), antisym chord 14.5 (r), sym chord 11.6 (q), sym beam 9.8 rad/s (hdot); on the current
# model (63 states, nacelle loops open) 16.56 / 14.45 / 11.60 / 9.63, within 2 % of the notches,
# kept; structural PI feedback (ratio 10, Eqn 6.7) on the modal
# accelerations isolated from the wing-tip accelerometers with the fuselage pair (Eqn 6.6);
# nacelle angle loops closed first with fixed gains (Sec. 6.1.2: 8 rad/s, damping 0.9 for a hinge
# inertia of ~3.0e4 slug ft^2 (the earlier model's nacelle 7,840 + rotor 22,300; this model's
# ~2.5e4, nacelle 9,200 + rotor 15,600, puts the loop at ~8.8 rad/s, damping ~0.99): P = J w^2,
# D = 2 zeta w J, lbf ft).
#
# Initial gains: rounded from a `design run` of this file on models/lctr2.yaml as committed with
# it (shafts 2.3 deg aft, theta0 -0.037; issue 10), started from the gains of the earlier model
# (commit 2688df9, shafts 4 deg forward): 117 s including the first trim (hard 10 s, soft 65 s
# stationary after 18 iterations, summed 27 s stalled), stable (largest real part -0.055 1/s),
# all 23 hard specs Level 1, soft 16 Level 1 / 6 Level 2 / 4 Level 3 (ModFoG2 pitch 1.105 and
# yaw 1.034, CrsMnG2.yaw 1.040: the regressive lag modes inside 0.1-4 rad/s; EigDpG1 5-10 rad/s),
# summed 7/2, checks 2 L1 / 1 L2 / 4 L3 (BnwAtH1.pitch phase delay 0.99 s from the lag-mode phase
# roll-off, EigDpG1 below 5 and 10-18 rad/s). `design run` of this file as committed (from these
# gains, plant cached): 52 s (setup 2 s, soft 20 s stationary, summed 26 s stalled), the same
# optimum. The numbers in the TRC paragraph above are those of the earlier model; the speed root
# they explain is held the same way on this one (TRC specs Level 1 but CrsMnG2, Level 2).
name: lctr_acah_full
plant:
  aircraft: models/lctr2.yaml
  condition: {speed_kt: 0}
  drop_states: [psi]
architecture:
  actuators: {natural_frequency_hz: 8.0, damping: 0.7, position_limit: 10.0, rate_limit: 100.0}
  delay_order: 2
  nacelles:
    - {torque: tau_nacelle_right, angle: angle_nacelle_right, rate: angle_dot_nacelle_right,
       proportional: 1.93e+6, derivative: 4.34e+5, command: nacelle_angle_cmd}
    - {torque: tau_nacelle_left, angle: angle_nacelle_left, rate: angle_dot_nacelle_left,
       proportional: 1.93e+6, derivative: 4.34e+5, command: nacelle_angle_cmd}
  signals:
    # Eqn 6.6: tip accelerations less the rigid-body part; p_dot = a_z(roll_ref) - a_z(cg),
    # r_dot = -(a_x(roll_ref) - a_x(cg)), arm 38.7 ft (Table B.2)
    a_z_modal_antisym: {combine: {a_z_wingtip_left: 0.5, a_z_wingtip_right: -0.5,
                                  a_z_roll_ref: 38.7, a_z_cg: -38.7}}
    a_z_modal_sym: {combine: {a_z_wingtip_left: 0.5, a_z_wingtip_right: 0.5, a_z_cg: -1.0}}
    a_x_modal_antisym: {combine: {a_x_wingtip_left: 0.5, a_x_wingtip_right: -0.5,
                                  a_x_roll_ref: 38.7, a_x_cg: -38.7}}
  turbulence:
    provenance: >-
      assumed: CETI form and hover parameters not available (Lusardi et al., JAHS 49(3) 2004,
      dissertation Ref. 106); first-order shaping filters gain*wb/(s+wb), gains 0.1 in, 1 rad/s
    strain: [strain_root_beam_wing_right]
    filters:
      roll: {gain: 0.1, break_frequency: 1.0}
      yaw: {gain: 0.1, break_frequency: 1.0}
      pitch: {gain: 0.1, break_frequency: 1.0}
      heave: {gain: 0.1, break_frequency: 1.0}
  axes:
    roll:
      stick: dlat
      actuator: dlat
      response: phi
      crossover: 2.0
      command_model: {type: acah, axis: lateral}
      delay: auto
      inverse: {type: fit, output: p, order: 1, range: [1.0, 10.0]}
      feedback:
        - {signal: phi, reference: 0, proportional: K_phi, integral_ratio: crossover/5}
        - {signal: p, reference: 1, proportional: K_p,
           notches: [{frequency: 16.5, damping_num: 0.07, damping_den: 0.6}]}
      structural:
        - {signal: a_z_modal_antisym, proportional: K_str_roll, pi_ratio: 10.0, integral_leak: 0.1}
    pitch:
      stick: dlon
      actuator: dlon
      response: theta
      crossover: 2.0
      command_model: {type: acah, axis: longitudinal}
      delay: auto
      inverse: {type: fit, output: q, order: 1, range: [1.0, 4.0]}
      feedback:
        - {signal: theta, reference: 0, proportional: K_theta, integral_ratio: crossover/5}
        - {signal: q, reference: 1, proportional: K_q,
           notches: [{frequency: 11.6, damping_num: 0.02, damping_den: 0.6}]}
    yaw:
      stick: dped
      actuator: dped
      response: r
      crossover: 2.0
      command_model: {type: yaw}
      delay: auto
      inverse: {type: fit, output: r, order: 0, range: [1.0, 4.0]}
      feedback:
        - {signal: r, reference: 0, proportional: K_r, integral_ratio: crossover/5,
           notches: [{frequency: 14.5, damping_num: 0.02, damping_den: 0.6}]}
      structural:
        - {signal: a_x_modal_antisym, proportional: K_str_yaw, pi_ratio: 10.0, integral_leak: 0.1}
    longitudinal_trc:
      stick: dlon_trc
      actuator: nacelle_angle_cmd
      actuator_dynamics: none
      response: u
      crossover: 0.4
      command_model: {type: trc}
      inverse: {gain: -2000.0, time_constant: 100.0, order: 0}
      feedback:
        - {signal: u, reference: 0, proportional: K_u, integral_ratio: crossover/5}
    heave:
      stick: dcol
      actuator: dcol
      response: hdot
      crossover: 1.5
      command_model: {type: heave}
      delay: auto
      inverse: {type: fit, output: hdot, order: 0, range: [1.0, 10.0]}
      feedback:
        - {signal: hdot, reference: 0, proportional: K_hdot, integral_ratio: crossover/5,
           notches: [{frequency: 9.8, damping_num: 0.21, damping_den: 0.6}]}
      structural:
        - {signal: a_z_modal_sym, proportional: K_str_heave, pi_ratio: 10.0, integral_leak: 0.1}
gains:
  K_phi: {initial: -19.4, bounds: [-60.0, 0.0], units: in/rad}
  K_p: {initial: -6.56, bounds: [-40.0, 0.0], units: in/(rad/s)}
  K_theta: {initial: -17.8, bounds: [-150.0, 0.0], units: in/rad}
  K_q: {initial: -19.2, bounds: [-120.0, 0.0], units: in/(rad/s)}
  K_u: {initial: -0.0112, bounds: [-0.1, 0.0], units: rad/(ft/s)}
  K_r: {initial: 12.9, bounds: [0.0, 300.0], units: in/(rad/s)}
  K_hdot: {initial: 0.66, bounds: [0.0, 2.0], units: in/(ft/s)}
  K_str_roll: {initial: -0.00236, bounds: [-0.1, 0.1], units: in/(ft/s^2)}
  K_str_yaw: {initial: -0.0125, bounds: [-0.1, 0.1], units: in/(ft/s^2)}
  K_str_heave: {initial: -0.000162, bounds: [-0.05, 0.05], units: in/(ft/s^2)}
specs:
  set: specs/acah_hover.yaml                # Table 6.1 (ACAH), all four axes
  override:
    OlpOpG1: {rate_limit: 100.0}
    ModFoG2: {w_range: [0.1, 4.0]}          # flexible-wing case (Table 6.1 footnote)
    # the TRC stick is not flown in ACAH: its command following is checked, not optimised (its
    # margins, disturbance rejection and crossover stay in the stages)
    ModFoG2.longitudinal_trc: {w_range: [0.01, 2.0], type: check}
    # the regressive lag modes of this rotor model (4.3-4.7 rad/s, damping 0.07-0.09, no lag
    # damper modelled) set EigDpG1 below 5 rad/s and no gain of this architecture moves them
    # (0.083 -> 0.078-0.092 over three runs); as a soft spec it stalls the soft stage at once
    # (minimax on a spec the gains cannot move), so it is a check here and reported Level 3
    EigDpG1.band_0_5: {type: check}
    RmsAcG1.strain_beam: {signal: strain_root_beam_wing_right}
  add:                                      # longitudinal TRC loop: specs/trc_hover.yaml values
    - {spec: StbMgG1, axes: [longitudinal_trc], parameters: {w_range: [0.01, 5.0]}}
    - {spec: NicMgG1, axes: [longitudinal_trc], parameters: {w_range: [0.01, 5.0]}}
    - {spec: ModFoG2, axes: [longitudinal_trc]}
    - {spec: DstBwG1, axes: [longitudinal_trc], parameters: {level12: 0.10, level23: 0.05}}
    - {spec: DstPkG1, axes: [longitudinal_trc], parameters: {level12: 5.0}}
    - {spec: CrsMnG2, axes: [longitudinal_trc], parameters: {level12: 0.4, level23: 0.2, w_range: [0.01, 5.0]}}
    - {spec: CrsLnG1, axes: [longitudinal_trc], parameters: {level12: 0.4, level23: 0.8, w_range: [0.01, 5.0]}}
    - {spec: RisLoG1, axes: [longitudinal_trc]}
optimizer: {max_iterations: 20}             # per stage; the soft stage stalls on plant-limited specs
