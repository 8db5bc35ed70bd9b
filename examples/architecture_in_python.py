"""A control architecture built in Python, without a design file.

The heave axis of the LCTR2 (published multi-body heave model, Eqns C.2-C.3): first-order heave
command model, a fitted inverse, proportional-integral feedback of the vertical rate and a
structural loop on the tip accelerometer, every object typed; then the broken-loop margins and
the specs of Table 6.1's heave axis at chosen gains, with their exact gradients.

    python examples/architecture_in_python.py
"""
from pathlib import Path

from workbench.control import (Actuator, Architecture, ArchitectureDefinition, AxisDefinition,
                               FeedbackDefinition, GainDefinition, InverseDefinition, SignalRef,
                               first_order_command_model, gain_table)
from workbench.design import load_spec_set
from workbench.lti import load_model

ROOT = Path(__file__).resolve().parents[1]
plant = load_model("heave_multibody")
print(f"plant {plant.name}: outputs {', '.join(plant.outputs)}")
structural_signal = next(o for o in plant.outputs if o.startswith("a_z"))
heave = AxisDefinition(
    name="heave", stick="dcol", actuator_input="dcol", response=SignalRef("hdot"),
    actuator=Actuator(8.0, 0.7), crossover=1.5, command_model=first_order_command_model("heave"),
    delay=Actuator(8.0, 0.7).equivalent_delay,
    inverse=InverseDefinition(order=0, fit_output="hdot", fit_range=(1.0, 10.0)),
    feedback=(FeedbackDefinition(SignalRef("hdot"), proportional="K_hdot", integral_ratio=0.3),
              FeedbackDefinition(SignalRef(structural_signal), proportional="K_str", integral_ratio=10.0,
                                 structural=True)))
gains = gain_table([GainDefinition("K_hdot", "free", initial=0.5, bounds=(0.0, 2.0)),
                    GainDefinition("K_str", "free", initial=-0.01, bounds=(-0.05, 0.05))])
architecture = Architecture(plant, ArchitectureDefinition(axes=(heave,)), gains, name="heave_in_python")
analysis = architecture.evaluate([0.5, -0.01])
specs = load_spec_set(ROOT / "specs" / "acah_hover.yaml", axes=architecture.axes())
for spec in specs:
    if spec.axis == "heave" and spec.type in ("hard", "soft"):
        r = spec.evaluate(analysis, gradient=True)
        print(f"{spec.id:18s} {spec.type:5s} normalized {r.normalized:+.3f} (Level {r.level}), "
              f"gradient {r.gradient.round(3).tolist()}")
