"""``export_loops``: every path as a LinearModel, equal to the Analysis, gains from result.json."""
import json

import numpy as np

from workbench.design import export_loops
from workbench.lti import LinearModel

W = np.logspace(-2, 2, 50)


def test_export_latdir_with_result_gains(latdir, tmp_path):
    _, arch = latdir
    gains = {"K_phi": -11.0, "K_str_yaw": 0.002}
    (tmp_path / "result.json").write_text(json.dumps({"gains": gains}))
    files = export_loops(arch.source, tmp_path / "loops", gains=tmp_path / "result.json")
    names = sorted(p.name for p in files)
    assert names == sorted(["broken_roll.npz", "broken_roll_nostruct.npz", "command_roll.npz",
                            "disturbance_roll.npz", "broken_yaw.npz", "broken_yaw_nostruct.npz",
                            "command_yaw.npz", "disturbance_yaw.npz", "closed_loop.npz"])
    free = arch.gain_table.free_from_mapping(gains)
    an = arch.evaluate(free)
    for axis in arch.axes():
        for kind, fname in (("broken", f"broken_{axis}"), ("broken_nostruct", f"broken_{axis}_nostruct"),
                            ("disturbance", f"disturbance_{axis}")):
            m = LinearModel.load(tmp_path / "loops" / f"{fname}.npz")
            want = an.response(kind, axis, W).value
            assert np.max(np.abs(m.freqresp(W)[:, 0, 0] - want) / np.abs(want)) < 1e-7
            assert m.metadata["gains"]["K_phi"] == -11.0
        m = LinearModel.load(tmp_path / "loops" / f"command_{axis}.npz")
        assert m.outputs == (f"{axis}/response", f"{axis}/command_model")
        H = m.freqresp(W)[:, :, 0]
        assert np.allclose(H[:, 0], an.response("command", axis, W).value, rtol=1e-7)
        assert np.allclose(H[:, 1], an.response("command_model", axis, W).value, rtol=1e-7)
    cl = LinearModel.load(tmp_path / "loops" / "closed_loop.npz")
    assert np.allclose(cl.A, arch.closed_loop_matrix(free)[0])
    assert cl.to_control().nstates == cl.n_states       # names python-control accepts
