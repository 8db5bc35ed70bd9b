# LCTR2 hover heave axis with the symmetric wing beam mode (App. C, Sec. 6.1).
# Plant: dissertation Eqns C.2-C.3 (published model heave_multibody), outputs incl. a_z_wingtip (C.13).
# Architecture: Fig. 6.1 model following; heave rate command (Eqn 6.2, 10 ft/s/in, 0.76 s);
# first-order inverse fitted 1-10 rad/s (Sec. 6.1.4); w (as hdot = -w) PI feedback with the integral
# ratio = crossover/5 (Sec. 6.1.7.1); structural PI on the isolated wing-tip modal acceleration
# (Eqn 6.6: tip acceleration minus the CG vertical acceleration), PI ratio 10 (Eqn 6.7);
# notches at the 9.73 rad/s symmetric beam mode (Eqn 6.4, Fig. 6.3); 8 Hz / 0.7 actuator.
name: lctr_hover_heave
plant:
  model: heave_multibody
architecture:
  actuators: {natural_frequency_hz: 8.0, damping: 0.7, position_limit: 10.0, rate_limit: 100.0}
  delay_order: 2
  signals:
    # Eqn 6.6 for the symmetric mode with one (combined) tip accelerometer: a_tip - a_CG
    a_z_modal_sym: {combine: {a_z_wingtip: 1.0, w_dot: -1.0}}
  turbulence:
    provenance: >-
      assumed: CETI form and hover parameters not available (Lusardi et al., JAHS 49(3) 2004,
      dissertation Ref. 106); first-order shaping filter gain*wb/(s+wb) on unit white noise,
      gain 0.1 in of collective, break frequency 1 rad/s
    strain: [strain_root_beam]
    filters:
      heave: {gain: 0.1, break_frequency: 1.0}
  axes:
    heave:
      stick: dcol
      actuator: dcol
      response: hdot
      crossover: 1.5
      command_model: {type: heave}          # 10 ft/s/in, tau 0.76 s (Eqn 6.2)
      delay: auto                           # actuator equivalent delay 2 zeta / wn
      inverse: {type: fit, output: hdot, order: 0, range: [1.0, 10.0]}
      # No feedforward notch: this is the StrFB configuration of Table 6.2 (notches on the rigid-body
      # feedback, structural feedback, none in the feedforward path), the design Secs. 6.2.3 and
      # 6.5 build on. A 9.73 rad/s feedforward notch (damping 0.08/0.5) costs 2(0.5-0.08)/9.73 =
      # 0.086 s of low-frequency phase delay in the command path (App. C.5: "loss of phase at low
      # frequencies due to the notch filter"), which with it kept FreHeH1 and ModFoG2 cannot reach
      # Level 1 together with CrsMnG2 and the beam-mode damping (optimiser stops at +0.16 on all).
      feedback:
        # hdot = -w: the heave "w feedback" compared with the commanded climb rate
        - {signal: hdot, reference: 0, proportional: K_hdot, integral_ratio: crossover/5,
           notches: [{frequency: 9.73, damping_num: 0.08, damping_den: 0.5}]}
      structural:
        # integral_leak: a 0.1 rad/s washout on the PI integrator, so the integral of an acceleration
        # (zero DC information) does not leave a marginal closed-loop eigenvalue at s = 0
        - {signal: a_z_modal_sym, proportional: K_str_heave, pi_ratio: 10.0, integral_leak: 0.1}
gains:
  K_hdot: {initial: 0.5, bounds: [0.0, 2.0], units: in/(ft/s)}
  # Start with the structural feedback engaged. From -0.01 the path to the optimum crosses gains
  # where the beam-mode crossing (~8.5 rad/s) lies just below the 10 rad/s structural edge with
  # the loop within 8 dB of 0 dB there, so the edge rule (workbench.specs.ranges) judges it by the
  # structural 8 dB / 60 deg zone; the optimiser then stops in a local optimum with the beam-mode
  # damping at 0.31 (EigDpG1.band_5_10 Level 2). From -0.03 it reaches K_str_heave = -0.0362,
  # every hard and soft spec Level 1, where the beam-mode crossing sits at 7.1 rad/s (PM 61.6 deg)
  # with the loop 8+ dB down at 10 rad/s. Judged by a 5-40 rad/s structural zone, that point
  # would be Level 2 on NicMgSt (+0.11): the fixed PI ratio of Eqn 6.7 leaves two gains for five
  # active requirements (a free structural integral gain reaches Level 1 either way).
  K_str_heave: {initial: -0.03, bounds: [-0.05, 0.05], units: in/(ft/s^2)}
specs:
  set: specs/acah_hover.yaml                # Table 6.1 (ACAH), heave axis
  override:
    OlpOpG1: {rate_limit: 100.0}            # the design's own actuator rate limit (architecture.actuators)
    # ADS-33E heave response: the first-order model is fitted to the 5 s vertical-rate step
    # response (hq_boundaries.md [V], heli-air.net HLSR heave criteria); the library default fit
    # (frequency domain over 0.1-10 rad/s) is marked "assumed" and puts the 9.73 rad/s beam mode
    # inside the fit range, which biases tau_hdot upward (0.26 s vs 0.19 s in time at one design).
    FreHeH1: {fit: time, duration: 5.0}
    ModFoG2: {w_range: [0.1, 4.0]}          # flexible-wing case (Table 6.1 footnote)
    # Sec. 6.2.2-6.2.3: Level 1/2 = the best strain RMS of this design WITHOUT structural feedback:
    # `python tests/benchmarks/strain_reference.py designs/lctr_hover_heave.yaml` fixes K_str_heave
    # at 0, makes this spec the stage-3 objective (other summed specs check-only; EigDpG1.band_5_10,
    # which no remaining gain can bring to Level 1, check-only) and runs the optimiser: 2.98218e-5
    # (K_hdot = 0.4774). Level 2/3 = 1.5 x that (chosen; the dissertation's own Level 2/3 came
    # from its DMO study and is not printed).
    RmsAcG1.strain_beam: {level12: 2.98218e-5, level23: 4.47327e-5}
optimizer: {max_iterations: 60}
dmo: {specs: [RmsAcG1.strain_beam], step_percent: 10, start_percent: -50}
