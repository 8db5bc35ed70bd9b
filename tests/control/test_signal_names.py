"""The controller's port names, ``<kind>:<name>`` (``workbench.control.signal_names``).

They are part of what a user reads: the exported control law takes ``y:<plant output>``, the
closed loop gives ``strain:<output>``, and an independent rebuild of the wiring (the python-control
benchmark) closes ``z:<use> -> v:<use>`` by name. Asserted: every kind reads back what it made,
names without a known prefix read as None, and the assembled architecture names its ports by
that one scheme.
"""
from workbench.control.signal_names import SignalKind


def test_every_kind_reads_back_what_it_made():
    """``parse(kind.of(base)) == (kind, base)``, also for bases with ``/`` and ``:`` in them."""
    for kind in SignalKind:
        for base in ("phi", "roll/fb0/phi/P", "a:b"):
            assert SignalKind.parse(kind.of(base)) == (kind, base)
    assert SignalKind.parse("roll/stick") is None
    assert SignalKind.parse("w:phi") is None


def test_the_architecture_names_its_ports_by_the_scheme(heave):
    """Gain ports follow the gain uses, sensor inputs the measured plant outputs, and the law
    and the closed loop expose the same names."""
    plant, arch = heave
    ic = arch.interconnection
    assert ic.gain_inputs == tuple(SignalKind.GAIN_INPUT.of(u.label) for u in arch.gain_uses)
    assert ic.gain_outputs == tuple(SignalKind.GAIN_OUTPUT.of(u.label) for u in arch.gain_uses)
    read = [SignalKind.parse(u) for u in arch.controller.inputs]
    assert [p[1] for p in read if p and p[0] is SignalKind.PLANT_OUTPUT] == list(ic.measured)
    assert set(ic.measured) <= set(plant.outputs)
    driven = [SignalKind.parse(y) for y in arch.controller.outputs]
    assert [p[1] for p in driven if p and p[0] is SignalKind.PLANT_INPUT] == list(ic.driven)
    sensors = [SignalKind.parse(u) for u in arch.control_law_signals()[0] if not u.endswith("/stick")]
    assert all(p[0] is SignalKind.PLANT_OUTPUT and p[1] in plant.outputs for p in sensors)
    strains = [SignalKind.STRAIN.of(s) for s in arch.strain_outputs]
    assert strains and set(strains) <= set(arch.closed_loop().outputs)
